#pragma once
// What the Python module keeps of a run besides the simulation's own state (docs/python.md,
// "Records"): the robots' FSM states (always: Simulation.fsm_populations()), and, when asked
// (Simulation.record), a record every `period` ticks of what the text output writes (poses, LED
// colours, FSM state changes) with the loop functions' results and the FSM populations, kept in
// memory as columns that become numpy arrays (Simulation.history()). Plain C++: the module
// fills it with the GIL released, after each tick.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "simulator/simulation.h"

namespace swarmanoid::python {

// How many robots are in each state of each state machine, followed through the state changes
// the controllers report (Simulation::StateChanges). A machine reports only its changes, so a
// robot that has not changed state yet is counted in its machine's start state as the first
// change of that machine by a robot of the same controller entry (the same <controllers>
// element) showed it: the `from` of that change. A machine appears once one of its robots has
// changed state.
class FsmPopulations {
 public:
  // Forgets every state: the robots of `simulation` at tick 0.
  void Reset(const sim::Simulation& simulation);
  void Note(const std::vector<sim::Simulation::RobotStateChange>& changes);
  struct Count {
    std::size_t machine, state;  // into Machines(), States()
    std::int64_t robots;
  };
  // Every (machine, state) some robot is in, machines and their states in the order they first
  // appeared.
  std::vector<Count> Counts() const;
  const std::vector<std::string>& Machines() const { return machines_; }
  const std::vector<std::string>& States() const { return states_; }

 private:
  std::size_t Intern(std::vector<std::string>& names, std::map<std::string, std::size_t>& ids, const std::string& name);
  std::vector<std::string> machines_, states_;
  std::map<std::string, std::size_t> machine_ids_, state_ids_;
  std::vector<std::size_t> label_of_robot_;  // robot index -> controller entry
  std::size_t labels_ = 0;
  // Per machine: each robot's state (-1: not reported yet), each entry's start state (-1: none
  // seen), and its states in the order they appeared.
  struct Machine {
    std::vector<std::int64_t> robot_state, start_state;
    std::vector<std::size_t> order;
  };
  std::vector<Machine> machine_data_;
};

struct RecordOptions {
  std::uint64_t period = 1;  // ticks between records (the current tick when it is a multiple)
  bool poses = true, leds = false, results = true, fsm = true;
};

// A record of the run, column by column: row t is the t-th recorded tick.
class Recorder {
 public:
  // Starts (again) from the current tick of `simulation`, forgetting the record so far.
  void Start(const RecordOptions& options, const sim::Simulation& simulation, const FsmPopulations& fsm);
  void Stop() { on_ = false; }
  bool On() const { return on_; }
  const RecordOptions& Options() const { return options_; }
  // After a tick: its state changes (all of them, as the text output's states_file has them),
  // then the record of the tick when it is due.
  void AfterTick(const sim::Simulation& simulation, const FsmPopulations& fsm);

  // tick per row; per entity (ids and types are the module's) its LED count.
  std::vector<std::uint64_t> ticks;
  std::vector<double> poses;          // rows x entities x (x, y, z, yaw)
  std::size_t leds_per_entity = 0;    // the most LEDs of any entity
  std::vector<std::uint32_t> led_counts;  // per entity
  std::vector<std::uint8_t> leds;     // rows x entities x leds_per_entity x (r, g, b); 0 past an entity's count
  // The loop functions' results, one column per name (NaN where a row lacks it).
  std::vector<std::string> result_names;
  std::vector<std::vector<double>> results;
  // FSM populations, one column per (machine, state) (0 where a row lacks it).
  std::vector<std::pair<std::string, std::string>> fsm_columns;
  std::vector<std::vector<std::int64_t>> fsm_counts;
  // Every state change since the record started: tick, robot (index in the space's robots),
  // machine, from, to, label.
  std::vector<std::uint64_t> change_ticks;
  std::vector<std::size_t> change_robots;
  std::vector<std::string> change_machines, change_from, change_to, change_labels;

 private:
  void Record(const sim::Simulation& simulation, const FsmPopulations& fsm);
  bool on_ = false;
  RecordOptions options_;
  std::map<std::string, std::size_t> result_index_;
  std::map<std::pair<std::string, std::string>, std::size_t> fsm_index_;
};

}  // namespace swarmanoid::python
