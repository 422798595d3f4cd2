#pragma once
// CCI_SequenceBehavior<TState>: sub-behaviors stepped in order on the same state. A later one
// overrides an earlier one only where it writes (each desire is one slot, the last write wins).
#include <memory>
#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"

namespace swarmanoid {

template <typename TState>
class CCI_SequenceBehavior : public CCI_Behavior<TState> {
 public:
  using Behavior = CCI_Behavior<TState>;

  explicit CCI_SequenceBehavior(std::string name) : Behavior(std::move(name)) {}

  // Appends a behavior, stepped after those already added; returns it.
  template <typename TBehavior>
  TBehavior& Add(std::unique_ptr<TBehavior> behavior) {
    TBehavior& ref = *behavior;
    children_.push_back(std::move(behavior));
    return ref;
  }

  void Init(const ConfigNode& params) override {
    for (auto& child : children_) Behavior::InitChild(*child, params);
  }
  void Step(TState& state) override {
    for (auto& child : children_) Behavior::StepChild(*child, state);
  }
  void Reset() override {
    for (auto& child : children_) child->Reset();
  }
  void Destroy() override {
    for (auto& child : children_) child->Destroy();
  }
  void Machines(std::vector<const FSM*>& out) const override {
    Behavior::Machines(out);
    for (const auto& child : children_) child->Machines(out);
  }
  std::vector<ParameterSpec> Parameters() const override {
    std::vector<ParameterSpec> specs;
    for (const auto& child : children_) AppendParameters(specs, child->Parameters());
    return specs;
  }

  std::size_t NumChildren() const { return children_.size(); }
  Behavior& Child(std::size_t i) { return *children_.at(i); }

 private:
  std::vector<std::unique_ptr<Behavior>> children_;
};

}  // namespace swarmanoid
