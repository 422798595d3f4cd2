#pragma once
// CCI_BehaviorController<TState>: a controller made of behaviors. Its control step is exactly
//
//   state.ReadState();  root->Step(state);  state.ApplyState();
//
// The root behavior is the one named by <params root_behavior="..."> among those the controller
// registers (RegisterBehaviors), or else the controller's own choice (CreateRootBehavior). Every
// attribute of <params> must be declared by a behavior (CCI_Behavior::Parameters) or by the
// controller (ControllerParameters): anything else is an error suggesting the near miss.
#include <memory>
#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/behavioral_toolkit/ci_behavior_factory.h"
#include "common/control_interface/ci_controller.h"
#include "common/utility/errors.h"

namespace swarmanoid {

template <typename TState>
class CCI_BehaviorController : public CCI_Controller {
 public:
  using Behavior = CCI_Behavior<TState>;
  static constexpr const char* kRootBehaviorAttribute = "root_behavior";

  void Init(const ConfigNode& params) override {
    RegisterBehaviors(behaviors_);
    state_ = TState(*this);
    if (params.Has(kRootBehaviorAttribute)) {
      const std::string name = params.Get<std::string>(kRootBehaviorAttribute);
      if (!behaviors_.Has(name)) params.Fail(behaviors_.UnknownMessage(name), kRootBehaviorAttribute);
      root_ = behaviors_.Create(name);
    } else {
      root_ = CreateRootBehavior(params);
    }
    if (!root_) throw LogicError("CreateRootBehavior returned no behavior");
    try {
      root_->Init(params);
    } catch (...) {
      RethrowWithContext("behavior " + root_->Name());
    }
    CheckParameters(params);
  }

  void ControlStep() override {
    if (!root_) [[unlikely]]
      throw LogicError("behavior controller stepped before Init");
    state_.ReadState();
    try {
      root_->Step(state_);
    } catch (...) {
      RethrowWithContext("behavior " + root_->Name());
    }
    state_.ApplyState();
  }

  void Reset() override {
    if (root_) root_->Reset();
  }
  void Destroy() override {
    if (root_) root_->Destroy();
  }

  TState& State() { return state_; }
  Behavior& Root() { return *root_; }
  const BehaviorFactory<TState>& Behaviors() const { return behaviors_; }

  // Every attribute <params> may carry: root_behavior, the controller's and the root behavior's.
  std::vector<std::string> AllowedParameterNames() const {
    std::vector<std::string> names = {kRootBehaviorAttribute};
    for (const auto& spec : ControllerParameters()) names.push_back(spec.name);
    if (root_)
      for (const auto& spec : root_->Parameters()) names.push_back(spec.name);
    return names;
  }

 protected:
  // The behaviors root_behavior may name.
  virtual void RegisterBehaviors(BehaviorFactory<TState>& factory) { (void)factory; }
  // The root behavior when <params> names none.
  virtual std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode& params) {
    std::string message = "this controller has no default behavior: set <params " +
                          std::string(kRootBehaviorAttribute) + "=\"...\">";
    const auto names = behaviors_.Names();
    if (!names.empty()) {
      message += " to one of:";
      for (const auto& n : names) message += " " + n;
    }
    if (params.Valid()) params.Fail(message);
    throw InputError("robot " + Id() + ": " + message);
  }
  // Attributes of <params> the controller reads itself.
  virtual std::vector<ParameterSpec> ControllerParameters() const { return {}; }

 private:
  void CheckParameters(const ConfigNode& params) const {
    if (params.Valid()) params.CheckAttributes(AllowedParameterNames());
  }

  BehaviorFactory<TState> behaviors_;
  TState state_;
  std::unique_ptr<Behavior> root_;
};

}  // namespace swarmanoid
