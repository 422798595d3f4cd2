#pragma once
// CCI_BehaviorController<TState>: a controller made of behaviors. Its control step is exactly
//
//   state.ReadState();  root->Step(state);  state.ApplyState();
//
// The root behavior is the one named by <params root_behavior="..."> among the behaviors of
// TState in the host's plugin registry (SWARMANOID_REGISTER_BEHAVIOR, ci_behavior_registry.h),
// or else the controller's own choice (CreateRootBehavior). Every attribute of <params> must be
// declared by a behavior (CCI_Behavior::Parameters) or by the controller
// (ControllerParameters): anything else is an error suggesting the near miss.
#include <memory>
#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/behavioral_toolkit/ci_behavior_registry.h"
#include "common/control_interface/ci_controller.h"
#include "common/utility/errors.h"

namespace swarmanoid {

template <typename TState>
class CCI_BehaviorController : public CCI_Controller {
 public:
  using Behavior = CCI_Behavior<TState>;
  static constexpr const char* kRootBehaviorAttribute = "root_behavior";

  void Init(const ConfigNode& params) override {
    state_ = TState(*this);
    if (params.Has(kRootBehaviorAttribute)) {
      const std::string name = params.Get<std::string>(kRootBehaviorAttribute);
      const BehaviorRegistry<TState> behaviors = Behaviors();
      if (!behaviors.Has(name)) params.Fail(behaviors.UnknownMessage(name), kRootBehaviorAttribute);
      root_ = behaviors.Create(name);
    } else {
      root_ = CreateRootBehavior(params);
    }
    if (!root_) throw LogicError("CreateRootBehavior returned no behavior");
    // A root made by hand finds behaviors by name too (a Lua sub-behavior, say).
    if (!root_->Plugins() && HasPlugins()) root_->SetPlugins(&Plugins());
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
  // The state of every machine in the behavior tree, the root's first.
  void CurrentStates(std::vector<MachineState>& out) const override {
    if (!root_) return;
    std::vector<const FSM*> machines;
    root_->Machines(machines);
    for (const FSM* m : machines) out.push_back({m->Name(), m->GetStateName()});
  }
  void Destroy() override {
    if (root_) root_->Destroy();
  }

  TState& State() { return state_; }
  Behavior& Root() { return *root_; }
  // The behaviors of TState in the host's registry (InputError when the host gave none).
  BehaviorRegistry<TState> Behaviors() const { return BehaviorRegistry<TState>(Plugins()); }

  // Every attribute <params> may carry: root_behavior, the controller's and the root behavior's.
  std::vector<std::string> AllowedParameterNames() const {
    std::vector<std::string> names = {kRootBehaviorAttribute};
    for (const auto& spec : ControllerParameters()) names.push_back(spec.name);
    if (root_)
      for (const auto& spec : root_->Parameters()) names.push_back(spec.name);
    return names;
  }

 protected:
  // The root behavior when <params> names none (Behaviors().Create(name) for a registered one).
  virtual std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode& params) {
    std::string message = "this controller has no default behavior: set <params " +
                          std::string(kRootBehaviorAttribute) + "=\"...\">";
    const auto names = HasPlugins() ? Behaviors().Names() : std::vector<std::string>();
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

  TState state_;
  std::unique_ptr<Behavior> root_;
};

}  // namespace swarmanoid
