#pragma once
// FSM: a finite state machine for behaviors. States have an integer id (usually an enum) and a
// name; transitions are labelled; Input(label) follows the current state's transition of that
// label. Combiners query sub-behaviors' machines with GetStateID().
//
// Every change of state is recorded (tick, machine, from, to, label) into a sink, normally the
// controller's StateChanges(), which the text output writes: Bind(state) at the start of a Step
// points the machine at the robot's sink and tick.
//
// Probabilistic transitions follow the response-threshold model: a stimulus N against a threshold
// k with steepness beta fires with P = N / (N + k^beta) (ResponseThresholdProbability), drawn from
// the robot's random stream (TryProbabilisticInput).
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/behavioral_toolkit/ci_robot_state.h"
#include "common/control_interface/ci_controller.h"
#include "common/utility/random.h"

namespace swarmanoid {

// P = N / (N + k^beta), in [0, 1]; 0 when N = 0. InputError for negative or non-finite inputs.
double ResponseThresholdProbability(double stimulus_n, double k, double beta);

class FSM {
 public:
  class State {
   public:
    State(int id, std::string name) : id_(id), name_(std::move(name)) {}
    int Id() const { return id_; }
    const std::string& Name() const { return name_; }
    // Input(label) in this state goes to `target` (a state id, possibly added later).
    // InputError when this state already has a transition with that label.
    State& AddTransition(std::string label, int target);

   private:
    friend class FSM;
    int id_;
    std::string name_;
    std::vector<std::pair<std::string, int>> transitions_;  // (label, target id)
  };

  explicit FSM(std::string machine_name = "fsm") : name_(std::move(machine_name)) {}

  // InputError when the id or the name is taken. The reference stays valid.
  State& AddState(int id, std::string name);
  // Same as GetState(from).AddTransition(label, target).
  void AddTransition(int from, std::string label, int target);
  State& GetState(int id);  // InputError for an unknown id
  // The state the machine starts in, and returns to on Reset (not recorded as a transition).
  void SetStartState(int id);
  void Reset();

  // Follows the current state's transition labelled `label`; an empty label means stay.
  // Returns true when the state changed (a transition to the same state is not recorded).
  // InputError when the current state has no such transition (naming it and the labels it has).
  bool Input(std::string_view label);
  // Draws one number from `random` and follows `label` with probability p (p in [0, 1]).
  // Returns whether the transition was taken.
  bool TryProbabilisticInput(std::string_view label, double p, RandomStream& random);

  int GetStateID() const;
  const std::string& GetStateName() const;
  const std::string& Name() const { return name_; }

  // Where transitions are recorded (null: nowhere) and the tick they are stamped with.
  void SetTrace(std::vector<CCI_Controller::StateChange>* sink) { sink_ = sink; }
  void SetTick(std::uint64_t tick) { tick_ = tick; }
  // Both from a robot state: its controller's StateChanges() and its tick.
  void Bind(const CCI_RobotState& state) {
    sink_ = state.StateChangeSink();
    tick_ = state.Tick();
  }

 private:
  const State& Current() const;
  std::size_t IndexOf(int id) const;  // states_.size() when unknown

  std::string name_;
  std::deque<State> states_;  // a deque: AddState's references stay valid
  std::size_t current_ = kNone;
  std::size_t start_ = kNone;
  std::vector<CCI_Controller::StateChange>* sink_ = nullptr;
  std::uint64_t tick_ = 0;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
};

}  // namespace swarmanoid
