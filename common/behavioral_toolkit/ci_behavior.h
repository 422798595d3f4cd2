#pragma once
// CCI_Behavior<TState>: one reusable piece of robot behavior, stepped once per tick on a robot
// state (CCI_FootBotState, ...). It reads the state's sensor snapshot and writes desired actuator
// values into it.
//
// A behavior is an FSM (the thesis's class diagram, Fig. 4.3: CCI_Behavior extends FSM): it
// builds its states and transitions with AddState, AddTransition and SetStartState, follows
// events with Input(label), and a combiner asks any sub-behavior b->GetStateID(). The machine
// is named after the behavior, and its changes go to the robot's state-change record once the
// behavior calls Bind(state) in its Step. A behavior without states (random walk, go to LED)
// simply adds none (HasStates() is false; GetStateID() is then a LogicError).
//
// Composition:
//   sequential  step sub-behaviors one after the other on the same state: a later one overrides
//               an earlier one exactly where it writes (subsumption), see CCI_SequenceBehavior;
//   parallel    step sub-behaviors on copies of the state, then a combiner decides what goes back
//               (TState::OverrideDesires), see user/behaviors/follow_led_chain.h.
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "common/behavioral_toolkit/fsm.h"
#include "common/configuration/config_node.h"
#include "common/plugin/plugin.h"
#include "common/utility/errors.h"

namespace swarmanoid {

// What a behavior tells about its last step, by name (the Lua toolkit's b:report(), logs):
// "obstacle_seen" -> true, "obstacle_angle" -> 0.3 (rad), "phase" -> "rotating".
struct BehaviorReport {
  using Value = std::variant<bool, std::int64_t, double, std::string>;
  std::vector<std::pair<std::string, Value>> values;  // in the order set

  void Set(std::string key, Value value) { values.emplace_back(std::move(key), std::move(value)); }
};

template <typename TState>
class CCI_Behavior : public FSM {
 public:
  using RobotState = TState;

  explicit CCI_Behavior(std::string name) : FSM(std::move(name)) {}
  ~CCI_Behavior() override = default;
  CCI_Behavior(const CCI_Behavior&) = delete;
  CCI_Behavior& operator=(const CCI_Behavior&) = delete;

  // `params` is the controller's <params> element (Valid() is false when it has none); a
  // behavior reads the attributes it declares in Parameters().
  virtual void Init(const ConfigNode& params) { (void)params; }
  virtual void Step(TState& state) = 0;
  // Back to the start state (FSM::Reset); overrides reset their own members and call it.
  void Reset() override { FSM::Reset(); }
  virtual void Destroy() {}
  // The attributes of <params> this behavior and its sub-behaviors read: the behavior controller
  // refuses any other, suggesting the near miss.
  virtual std::vector<ParameterSpec> Parameters() const { return {}; }
  // The prefix its <params> attributes share ("random_walk" for random_walk_min_speed), which
  // scripts leave out (the Lua toolkit's behavior("random_walk", {min_speed = 2})); empty when
  // they share none.
  virtual std::string ParameterPrefix() const { return {}; }
  // What it saw and decided in its last step, for scripts (its public getters, by name).
  virtual void Report(BehaviorReport& report) const { (void)report; }
  // Its state machine, when it has states, then those of the sub-behaviors it steps that have
  // states (composites override this): what CCI_Controller::CurrentStates reports.
  virtual void Machines(std::vector<const FSM*>& out) const {
    if (HasStates()) out.push_back(this);
  }

  // The plugin registry it was made from (BehaviorRegistry::Create, the behavior controller),
  // where it finds behaviors and utilities by name; InitChild hands it on to sub-behaviors.
  // Null for a behavior made by hand outside a controller.
  const PluginRegistry* Plugins() const { return plugins_; }
  void SetPlugins(const PluginRegistry* plugins) { plugins_ = plugins; }

 protected:
  // Steps a sub-behavior, naming it in any error ("behavior go_to_led: ...").
  static void StepChild(CCI_Behavior& child, TState& state) {
    try {
      child.Step(state);
    } catch (...) {
      RethrowWithContext("behavior " + child.Name());
    }
  }
  // Inits a sub-behavior (which gets this behavior's registry when it has none), naming it in
  // any error.
  void InitChild(CCI_Behavior& child, const ConfigNode& params) const {
    if (!child.plugins_) child.plugins_ = plugins_;
    try {
      child.Init(params);
    } catch (...) {
      RethrowWithContext("behavior " + child.Name());
    }
  }

 private:
  const PluginRegistry* plugins_ = nullptr;
};

// Appends `more` to `specs`, skipping names already there (sub-behaviors sharing parameters).
inline void AppendParameters(std::vector<ParameterSpec>& specs, const std::vector<ParameterSpec>& more) {
  for (const auto& spec : more) {
    bool seen = false;
    for (const auto& s : specs) seen = seen || s.name == spec.name;
    if (!seen) specs.push_back(spec);
  }
}

// A default value as the text of a ParameterSpec ("0.5", "12", "true"), so that a behavior's
// defaults are written once, in its parameter struct.
template <typename T>
std::string DefaultText(const T& value) {
  std::ostringstream out;
  if constexpr (std::is_same_v<T, bool>)
    out << (value ? "true" : "false");
  else
    out << value;
  return out.str();
}

}  // namespace swarmanoid
