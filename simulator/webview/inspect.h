#pragma once
// What the viewer's inspector shows of one entity (the `inspect` message, docs/viewer.md), and
// what a live run keeps for it: each robot's FSM states and last transitions, its last log
// lines. Sent only for the robots a page selected, a few times a second.
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace swarmanoid {
class ConfigDocument;
}
namespace swarmanoid::sim {
class Simulation;
}

namespace swarmanoid::webview {

inline constexpr std::size_t kKeptTransitions = 8;  // per robot
inline constexpr std::size_t kKeptLogLines = 20;    // per robot
inline constexpr std::size_t kMaxLogLineBytes = 500;

// Per robot (by index in Space::Robots()): FSM states and their last transitions, and the last
// lines its controller logged.
class RobotNotes {
 public:
  struct Transition {
    std::uint64_t tick;
    std::string machine, from, to, label;
  };
  // Starts over for a run at tick 0: each robot's machines in the states its controller reports
  // (CCI_Controller::CurrentStates), the rest unknown until their first transition.
  void Reset(const sim::Simulation& simulation);
  // The tick's FSM changes (Simulation::StateChanges).
  void Note(const sim::Simulation& simulation);
  // A log line, from any thread: kept for the robot `prefix` names (Log's thread prefix, the
  // robot's id); lines of no robot are not kept.
  void Logged(const std::string& prefix, const std::string& line);

  const std::map<std::string, std::string>& States(std::size_t robot) const { return fsm_[robot]; }
  const std::deque<Transition>& Transitions(std::size_t robot) const { return transitions_[robot]; }
  std::vector<std::string> Logs(const std::string& robot_id) const;
  // Robots per FSM state, "machine:state" -> count (the page's population plot).
  const std::map<std::string, std::size_t>& Population() const { return population_; }
  std::size_t Robots() const { return fsm_.size(); }
  // The `fsm` message: each robot's state of its first machine (by name), as an index into
  // "labels" ("machine:state"), for the robots whose state changed since the last call (every
  // robot whose state is known when `full`): "changed" lists entity index, label index pairs.
  // Empty when nothing changed and not `full`.
  std::string FsmJson(const sim::Simulation& simulation, bool full);

 private:
  std::vector<std::map<std::string, std::string>> fsm_;
  std::vector<std::deque<Transition>> transitions_;
  std::map<std::string, std::size_t> population_;
  std::vector<std::string> labels_;
  std::unordered_map<std::string, std::size_t> label_ids_;
  std::vector<std::size_t> changed_;  // robots, since the last FsmJson
  mutable std::mutex log_mutex_;
  std::unordered_map<std::string, std::deque<std::string>> logs_;
};

// Each <controllers> entry's <params> as a JSON object, by the entry's id.
std::map<std::string, std::string> ControllerParams(const ConfigDocument& document);

// The `inspect` message for entity `id`: pose (as the text output writes it), LEDs, for a robot
// its controller and parameters, every sensor's readings and every actuator's last values, FSM
// states, last transitions and log lines, and the overlay the page draws in the world (the
// proximity rays, lines to the LEDs its cameras see, its range-and-bearing links). An
// `inspect_error` message when there is no such entity.
std::string InspectJson(const sim::Simulation& simulation, const RobotNotes& notes,
                        const std::map<std::string, std::string>& params, const std::string& id);

}  // namespace swarmanoid::webview
