#include "simulator/python/recording.h"

#include <algorithm>
#include <limits>

#include "simulator/entity.h"

namespace swarmanoid::python {

// --- FsmPopulations ---------------------------------------------------------------------------

void FsmPopulations::Reset(const sim::Simulation& simulation) {
  machines_.clear();
  states_.clear();
  machine_ids_.clear();
  state_ids_.clear();
  machine_data_.clear();
  // Robots of one controller entry share a start state; the host's label names the entry.
  std::map<std::string, std::size_t> labels;
  const auto& robots = simulation.GetSpace().Robots();
  label_of_robot_.assign(robots.size(), 0);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const auto& part = robots[r]->controllable;
    const std::string label = part && part->host ? part->host->Label() : "";
    label_of_robot_[r] = labels.emplace(label, labels.size()).first->second;
  }
  labels_ = labels.size();
}

std::size_t FsmPopulations::Intern(std::vector<std::string>& names, std::map<std::string, std::size_t>& ids,
                                   const std::string& name) {
  const auto [it, added] = ids.emplace(name, names.size());
  if (added) names.push_back(name);
  return it->second;
}

void FsmPopulations::Note(const std::vector<sim::Simulation::RobotStateChange>& changes) {
  for (const auto& c : changes) {
    if (c.robot >= label_of_robot_.size()) continue;
    const std::size_t m = Intern(machines_, machine_ids_, c.change.machine);
    if (m == machine_data_.size()) {
      machine_data_.push_back({std::vector<std::int64_t>(label_of_robot_.size(), -1),
                               std::vector<std::int64_t>(labels_, -1), {}});
    }
    Machine& machine = machine_data_[m];
    auto seen = [&](std::int64_t s) {
      for (std::size_t k : machine.order)
        if (static_cast<std::int64_t>(k) == s) return;
      machine.order.push_back(static_cast<std::size_t>(s));
    };
    const auto from = static_cast<std::int64_t>(Intern(states_, state_ids_, c.change.from));
    const auto to = static_cast<std::int64_t>(Intern(states_, state_ids_, c.change.to));
    std::int64_t& start = machine.start_state[label_of_robot_[c.robot]];
    if (start < 0) start = from;
    seen(from);
    seen(to);
    machine.robot_state[c.robot] = to;
  }
}

std::vector<FsmPopulations::Count> FsmPopulations::Counts() const {
  std::vector<Count> out;
  std::vector<std::int64_t> count(states_.size());
  for (std::size_t m = 0; m < machine_data_.size(); ++m) {
    const Machine& machine = machine_data_[m];
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t r = 0; r < machine.robot_state.size(); ++r) {
      std::int64_t s = machine.robot_state[r];
      if (s < 0) s = machine.start_state[label_of_robot_[r]];  // not changed yet: its start state
      if (s >= 0) ++count[static_cast<std::size_t>(s)];
    }
    for (std::size_t s : machine.order)
      if (count[s] > 0) out.push_back({m, s, count[s]});
  }
  return out;
}

// --- Recorder ---------------------------------------------------------------------------------

namespace {
// The last whole tick: after Simulation::Sense (the vectorised environment between its steps)
// the next tick has begun, but the world is still that of the one before.
std::uint64_t WholeTick(const sim::Simulation& simulation) {
  return simulation.Tick() - (simulation.Sensed() ? 1 : 0);
}
}  // namespace

void Recorder::Start(const RecordOptions& options, const sim::Simulation& simulation, const FsmPopulations& fsm) {
  const RecordOptions kept = options;  // may be this recorder's own
  *this = Recorder();
  options_ = kept;
  on_ = options.period > 0;
  if (!on_) return;
  const auto& entities = simulation.GetSpace().Entities();
  led_counts.assign(entities.size(), 0);
  for (std::size_t i = 0; i < entities.size(); ++i) {
    led_counts[i] = entities[i]->leds ? static_cast<std::uint32_t>(entities[i]->leds->leds.size()) : 0;
    leds_per_entity = std::max<std::size_t>(leds_per_entity, led_counts[i]);
  }
  if (WholeTick(simulation) % options_.period == 0) Record(simulation, fsm);
}

void Recorder::AfterTick(const sim::Simulation& simulation, const FsmPopulations& fsm) {
  if (!on_) return;
  for (const auto& c : simulation.StateChanges()) {
    change_ticks.push_back(c.change.tick);
    change_robots.push_back(c.robot);
    change_machines.push_back(c.change.machine);
    change_from.push_back(c.change.from);
    change_to.push_back(c.change.to);
    change_labels.push_back(c.change.label);
  }
  if (simulation.Tick() % options_.period == 0) Record(simulation, fsm);
}

void Recorder::Record(const sim::Simulation& simulation, const FsmPopulations& fsm) {
  const std::size_t row = ticks.size();
  ticks.push_back(WholeTick(simulation));
  const auto& entities = simulation.GetSpace().Entities();
  if (options_.poses) {
    poses.reserve(poses.size() + entities.size() * 4);
    for (const auto& e : entities) {
      const auto& b = e->body;
      poses.insert(poses.end(), {b.position.x(), b.position.y(), b.position.z(), b.yaw.Value()});
    }
  }
  if (options_.leds) {
    leds.resize(leds.size() + entities.size() * leds_per_entity * 3, 0);
    std::uint8_t* out = leds.data() + row * entities.size() * leds_per_entity * 3;
    for (std::size_t i = 0; i < entities.size(); ++i) {
      if (!entities[i]->leds) continue;
      const auto& ring = entities[i]->leds->leds;
      for (std::size_t k = 0; k < ring.size() && k < leds_per_entity; ++k) {
        std::uint8_t* rgb = out + (i * leds_per_entity + k) * 3;
        rgb[0] = ring[k].color.r;
        rgb[1] = ring[k].color.g;
        rgb[2] = ring[k].color.b;
      }
    }
  }
  if (options_.results) {
    for (auto& column : results) column.push_back(std::numeric_limits<double>::quiet_NaN());
    if (const auto* lf = simulation.GetLoopFunctions()) {
      for (const auto& [name, value] : lf->Results()) {
        auto [it, added] = result_index_.emplace(name, result_names.size());
        if (added) {
          result_names.push_back(name);
          results.emplace_back(row + 1, std::numeric_limits<double>::quiet_NaN());
        }
        results[it->second][row] = value;
      }
    }
  }
  if (options_.fsm) {
    for (auto& column : fsm_counts) column.push_back(0);
    for (const auto& c : fsm.Counts()) {
      std::pair<std::string, std::string> key{fsm.Machines()[c.machine], fsm.States()[c.state]};
      auto [it, added] = fsm_index_.emplace(key, fsm_columns.size());
      if (added) {
        fsm_columns.push_back(std::move(key));
        fsm_counts.emplace_back(row + 1, 0);
      }
      fsm_counts[it->second][row] = c.robots;
    }
  }
}

}  // namespace swarmanoid::python
