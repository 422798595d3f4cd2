// phatbot_loop_functions — what the phat-bot experiments measure.
//
// Assembly (every tick): the foot-bots whose gripper holds the hand-bot, each put in the slot
// its bearing around the hand-bot falls in (hand-bot frame, CCW from its front):
//
//                front (arms)                 left   45..135 deg
//          too close |  too close             back   beyond +-135 deg
//            -min_arm_angle..+min_arm_angle   right  -135..-45 deg
//     right ---------+--------- left          too close to the arms: |bearing| < min_arm_angle
//                   back
//
// The phat-bot is assembled when exactly three foot-bots hold the hand-bot, one per slot, none
// too close to the arms, and no foot-bot holds another foot-bot (with stop_when_assembled the
// run ends one tick later, when the last robot's machine has seen its grip). Results: assembled (0/1),
// ticks_to_assemble (the first tick it was, only when it was), attached, left, back, right,
// too_close, footbot_grips, roles_correct (attached robots whose assemble machine went to
// gripped with the label of the slot they are in), max_per_slot (the most foot-bots ever
// attached to one slot during the run), slot_offset_deg (the farthest an attached robot's bearing
// is from its slot's centre, degrees).
//
// Corridor (with goal_x): the run ends when the hand-bot's centre reaches x >= goal_x.
// Results: reached (0/1), ticks_to_goal (the tick it did, or the last tick), timed_out (0/1).
//
// The hand-bot's push cue: cue_fires (how many times its handbot_push_cue machine left quiet
// for a cue) and cue_ticks (ticks spent showing a cue); 0 for a hand-bot without the cue.
//
// Race (race="push:hb_push pull:hb_pull", with goal_x; thesis §5.4.2, Fig. 5.7a): several
// phat-bots in one arena, each named after its strategy and its hand-bot. The run ends when all
// have reached goal_x (or at the experiment's length). Results per name: <name>_ticks (the tick
// its hand-bot reached goal_x, or the last tick), <name>_timed_out (0/1), <name>_reached (0/1),
// <name>_attached, <name>_cue_fires; and all_reached (0/1). The handbot attribute is then not
// used.
//
// Populations: with states_file, one CSV row per tick with how many foot-bots are in each
// state of the phat-bot's machines (the swarm-level FSM): explore, approach, gripped (machine
// assemble) until a robot starts moving (assemble_and_move -> move, or any change of the push
// or pull machine), then phototaxis, avoid, avoid_induced_left, avoid_induced_right.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/logging/log.h"
#include "common/utility/errors.h"
#include "simulator/entity.h"
#include "simulator/output_folder.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"
#include "simulator/space.h"

namespace {

using namespace swarmanoid;

constexpr double kDegree = math::kPi / 180.0;
constexpr std::array<const char*, 7> kStates = {"explore",    "approach", "gripped",           "phototaxis",
                                                "avoid",      "avoid_induced_left", "avoid_induced_right"};

int StateIndex(const std::string& name) {
  for (std::size_t i = 0; i < kStates.size(); ++i)
    if (name == kStates[i]) return static_cast<int>(i);
  return -1;
}

class PhatBotLoopFunctions : public sim::LoopFunctions {
 public:
  void Init(const ConfigNode& xml, sim::Simulation& simulation) override {
    simulation_ = &simulation;
    min_arm_angle_ = xml.GetInRange("min_arm_angle", 50.0, 0.0, 135.0) * kDegree;
    stop_when_assembled_ = xml.Get<bool>("stop_when_assembled", false);
    if (xml.Has("goal_x")) goal_x_ = xml.Get<double>("goal_x");
    if (goal_x_ && !std::isfinite(*goal_x_)) xml.Fail("expected a finite x (m)", "goal_x");
    if (xml.Has("race")) {
      if (!goal_x_) xml.Fail("a race needs goal_x (where the corridor ends)", "race");
      std::istringstream entries(xml.Get<std::string>("race"));
      for (std::string entry; entries >> entry;) {
        const auto colon = entry.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == entry.size())
          xml.Fail("expected name:hand-bot pairs separated by spaces, found \"" + entry + "\"", "race");
        const std::string name = entry.substr(0, colon);
        for (const auto& p : phatbots_)
          if (p.name == name) xml.Fail("the name \"" + name + "\" is given twice", "race");
        phatbots_.push_back(MakePhatBot(xml, "race", name, entry.substr(colon + 1)));
      }
      if (phatbots_.empty()) xml.Fail("expected at least one name:hand-bot pair", "race");
      race_ = true;
    } else {
      phatbots_.push_back(MakePhatBot(xml, "handbot", "", xml.Get<std::string>("handbot", "hb0")));
    }
    const auto& robots = simulation.GetSpace().Robots();
    track_.assign(robots.size(), Track{});
    if (xml.Has("states_file")) {
      // In the run's output folder, opened once the whole file has loaded.
      states_ = &simulation.Outputs().ClaimFile(xml, "states_file");
      std::string header = "tick";
      for (const char* s : kStates) header += std::string(",") + s;
      states_->Write(header + "\n");
    }
    Measure();
    WritePopulations();
  }

  void PostStep() override {
    Follow(simulation_->StateChanges());
    Measure();
    WritePopulations();
  }

  bool IsExperimentFinished() override {
    if (goal_x_) {
      bool all = true;
      for (const auto& p : phatbots_) all = all && p.reached_tick > 0;
      if (all) return true;
    }
    // One tick after assembling, so that the last robot's machine has seen its grip too.
    const PhatBot& main = phatbots_.front();
    return !race_ && stop_when_assembled_ && main.assembled_tick > 0 && simulation_->Tick() > main.assembled_tick;
  }


  std::map<std::string, double> Results() const override {
    std::map<std::string, double> r;
    const double last_tick = static_cast<double>(simulation_->Tick());
    if (race_) {
      bool all = true;
      for (const auto& p : phatbots_) {
        r[p.name + "_ticks"] = p.reached_tick > 0 ? static_cast<double>(p.reached_tick) : last_tick;
        r[p.name + "_timed_out"] = p.reached_tick > 0 ? 0.0 : 1.0;
        r[p.name + "_reached"] = p.reached_tick > 0 ? 1.0 : 0.0;
        r[p.name + "_attached"] = static_cast<double>(p.last.attached);
        r[p.name + "_cue_fires"] = static_cast<double>(p.cue_fires);
        all = all && p.reached_tick > 0;
      }
      r["all_reached"] = all ? 1.0 : 0.0;
      return r;
    }
    const PhatBot& p = phatbots_.front();
    r = {
        {"assembled", p.assembled_now || p.assembled_tick > 0 ? 1.0 : 0.0},
        {"attached", static_cast<double>(p.last.attached)},
        {"left", static_cast<double>(p.last.per_slot[0])},
        {"back", static_cast<double>(p.last.per_slot[1])},
        {"right", static_cast<double>(p.last.per_slot[2])},
        {"too_close", static_cast<double>(p.last.too_close)},
        {"footbot_grips", static_cast<double>(p.last.footbot_grips)},
        {"roles_correct", static_cast<double>(p.last.roles_correct)},
        {"max_per_slot", static_cast<double>(p.max_per_slot)},
        {"slot_offset_deg", p.last.max_offset / kDegree},
        {"cue_fires", static_cast<double>(p.cue_fires)},
        {"cue_ticks", static_cast<double>(p.cue_ticks)},
    };
    if (p.assembled_tick > 0) r["ticks_to_assemble"] = static_cast<double>(p.assembled_tick);
    if (goal_x_) {
      r["reached"] = p.reached_tick > 0 ? 1.0 : 0.0;
      r["timed_out"] = p.reached_tick > 0 ? 0.0 : 1.0;
      r["ticks_to_goal"] = p.reached_tick > 0 ? static_cast<double>(p.reached_tick) : last_tick;
    }
    return r;
  }

 private:
  // One robot's place in the machines.
  struct Track {
    int assemble = 0;    // index in kStates: explore, approach, gripped
    int mover = 3;       // phototaxis, avoid, avoid_induced_*
    bool moving = false;
    int believed = -1;   // the slot of its grip_* label: 0 left, 1 back, 2 right
  };
  struct Snapshot {
    int attached = 0, too_close = 0, footbot_grips = 0, roles_correct = 0;
    double max_offset = 0.0;  // rad: the farthest an attached robot is from its slot's centre
    std::array<int, 3> per_slot = {0, 0, 0};
  };
  // One phat-bot: its hand-bot and what is measured of it.
  struct PhatBot {
    std::string name;  // empty unless racing
    const sim::Entity* handbot = nullptr;
    std::size_t robot = 0;  // the hand-bot's index among the robots
    Snapshot last;
    int max_per_slot = 0;
    bool assembled_now = false;
    std::uint64_t assembled_tick = 0, reached_tick = 0;
    int cue_fires = 0;
    std::uint64_t cue_ticks = 0;
    bool cue_on = false;
  };

  PhatBot MakePhatBot(const ConfigNode& xml, const char* attribute, const std::string& name, const std::string& id) {
    PhatBot p;
    p.name = name;
    p.handbot = simulation_->GetSpace().Find(id);
    if (!p.handbot || p.handbot->Type() != "hand-bot") xml.Fail("expected the id of a hand-bot, found \"" + id + "\"", attribute);
    const auto& robots = simulation_->GetSpace().Robots();
    p.robot = static_cast<std::size_t>(std::find(robots.begin(), robots.end(), p.handbot) - robots.begin());
    return p;
  }

  void Follow(const std::vector<sim::Simulation::RobotStateChange>& changes) {
    for (const auto& c : changes) {
      Track& t = track_[c.robot];
      const auto& m = c.change.machine;
      if (m == "assemble") {
        if (int i = StateIndex(c.change.to); i >= 0) t.assemble = i;
        if (c.change.label == "grip_left") t.believed = 0;
        if (c.change.label == "grip_back") t.believed = 1;
        if (c.change.label == "grip_right") t.believed = 2;
      } else if (m == "assemble_and_move" && c.change.to == "move") {
        t.moving = true;
      } else if (m == "push" || m == "pull") {
        t.moving = true;
        if (int i = StateIndex(c.change.to); i >= 0) t.mover = i;
      } else if (m == "handbot_push_cue") {
        for (auto& p : phatbots_) {
          if (p.robot != c.robot) continue;
          if (c.change.from == "quiet") ++p.cue_fires;
          p.cue_on = c.change.to != "quiet";
        }
      }
    }
  }

  void Measure() {
    for (auto& p : phatbots_) Measure(p);
  }

  void Measure(PhatBot& p) {
    Snapshot s;
    const sim::BodyPart& h = p.handbot->body;
    const auto& robots = simulation_->GetSpace().Robots();
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const sim::Entity* r = robots[k];
      if (r->Type() != "foot-bot") continue;
      const auto* link = r->FindPart<sim::GripperLinkPart>();
      if (!link || !link->gripped) continue;
      if (link->gripped->Type() != "hand-bot") {
        ++s.footbot_grips;
        continue;
      }
      if (link->gripped != p.handbot) continue;
      ++s.attached;
      // The robot's bearing in the hand-bot's frame.
      const math::Vector2 d = r->body.position.head<2>() - h.position.head<2>();
      const double bearing = math::AngleDifference(math::Angle(d), h.yaw).Value();
      const double a = std::abs(bearing);
      if (a < min_arm_angle_) ++s.too_close;
      int slot = -1;
      if (a > 135 * kDegree)
        slot = 1;
      else if (bearing >= 45 * kDegree)
        slot = 0;
      else if (bearing <= -45 * kDegree)
        slot = 2;
      if (slot >= 0) {
        ++s.per_slot[slot];
        const double centre = slot == 0 ? math::kPi / 2 : slot == 1 ? math::kPi : -math::kPi / 2;
        s.max_offset = std::max(s.max_offset, std::abs(math::AngleDifference(math::Radians(bearing), math::Radians(centre)).Value()));
      }
      if (slot >= 0 && track_[k].believed == slot) ++s.roles_correct;
    }
    for (int n : s.per_slot) p.max_per_slot = std::max(p.max_per_slot, n);
    p.last = s;
    p.assembled_now = s.attached == 3 && s.per_slot == std::array<int, 3>{1, 1, 1} && s.too_close == 0 &&
                      s.footbot_grips == 0;
    if (p.assembled_now && p.assembled_tick == 0) p.assembled_tick = simulation_->Tick();
    if (goal_x_ && p.reached_tick == 0 && h.position.x() >= *goal_x_) p.reached_tick = simulation_->Tick();
    if (p.cue_on) ++p.cue_ticks;
  }

  void WritePopulations() {
    if (!states_) return;
    std::array<int, kStates.size()> n{};
    const auto& robots = simulation_->GetSpace().Robots();
    for (std::size_t k = 0; k < robots.size(); ++k) {
      if (robots[k]->Type() != "foot-bot") continue;
      const Track& t = track_[k];
      ++n[t.moving ? t.mover : t.assemble];
    }
    std::string row = std::to_string(simulation_->Tick());
    for (int v : n) {
      row += ',';
      row += std::to_string(v);
    }
    states_->Write(row + "\n");
  }

  sim::Simulation* simulation_ = nullptr;
  std::vector<PhatBot> phatbots_;  // one, or the race's
  bool race_ = false;
  std::vector<Track> track_;
  std::optional<double> goal_x_;
  double min_arm_angle_ = 50 * kDegree;
  bool stop_when_assembled_ = false;
  sim::OutputFile* states_ = nullptr;
};

}  // namespace

SWARMANOID_REGISTER_LOOP_FUNCTIONS(
    PhatBotLoopFunctions,
    {.name = "phatbot_loop_functions",
     .short_description = "Phat-bot metrics: assembly, time to the corridor's end, the push cue, the race, state populations",
     .long_description = "Assembled: exactly three foot-bots hold the hand-bot, one per slot (left, back, "
                         "right), none within min_arm_angle of its front. With goal_x the run ends when "
                         "the hand-bot reaches it. states_file gets the FSM state populations per tick.",
     .author = "swarmanoid",
     .parameters = {{"handbot", "string", "hb0", "", "the hand-bot's id"},
                    {"race", "string", "(none)", "",
                     "name:hand-bot pairs (e.g. \"push:hb_push pull:hb_pull\"): one phat-bot each, results <name>_ticks, "
                     "<name>_timed_out; needs goal_x"},
                    {"min_arm_angle", "double", "50", "degrees", "attached closer to the front is too close to the arms"},
                    {"stop_when_assembled", "bool", "false", "", "end the run once assembled"},
                    {"goal_x", "double", "(none)", "m", "end the run when the hand-bot's centre reaches this x (none: no goal)"},
                    {"states_file", "string", "(none)", "", "CSV of the state populations per tick, in the output folder (none: not written)"}}})
