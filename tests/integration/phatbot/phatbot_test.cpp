// The phat-bot experiments (experiments/assembly.xml, assembly_response_threshold.xml,
// phatbot_push.xml, phatbot_pull.xml, phatbot_race.xml, assemble_and_move.xml) run in-process
// with the real plugins, a few seeds each: assembly succeeds (three foot-bots, one per slot,
// never two at one slot), pushing and pulling both bring the phat-bot to the end of the
// corridor with the thesis's colour protocol and roles, the compound moves at its foot-bots'
// speed, the hand-bot's push cue fires whenever a gripper passes an obstacle, and the race
// reports both strategies.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "integration/harness.h"
#include "plugins/robots/handbot/handbot_entity.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

struct Outcome {
  std::map<std::string, double> results;
  std::uint64_t ticks = 0;
  std::vector<std::string> states_csv;  // the populations file's lines
};

// A per-process temporary path (tests of several worktrees run at once).
std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("phatbot_test_" + std::to_string(getpid()) + "_" + name);
}

Outcome RunExperiment(const std::string& file, std::uint64_t seed) {
  auto doc = ConfigDocument::LoadFile(file);
  const auto csv = TempPath(std::filesystem::path(file).stem().string() + "_" + std::to_string(seed) + ".csv");
  doc.ApplyOverride("loop_functions/@states_file=" + csv.string());
  sim::RunOptions options;
  options.seed = seed;
  sim::Simulation s;
  s.Load(doc, WithTestOutputs(options));
  while (!s.IsFinished()) s.Step();
  Outcome o;
  o.results = s.GetLoopFunctions()->Results();
  o.ticks = s.Tick();
  s.Finish();
  std::istringstream lines(ReadFile(csv.string()));
  for (std::string line; std::getline(lines, line);) o.states_csv.push_back(line);
  std::filesystem::remove(csv);
  return o;
}

// Column `name` of the populations CSV, per tick.
std::vector<int> Column(const Outcome& o, const std::string& name) {
  std::vector<int> values;
  REQUIRE_FALSE(o.states_csv.empty());
  std::vector<std::string> header;
  std::istringstream h(o.states_csv[0]);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  const auto col = std::find(header.begin(), header.end(), name) - header.begin();
  REQUIRE(col < static_cast<long>(header.size()));
  for (std::size_t i = 1; i < o.states_csv.size(); ++i) {
    std::istringstream row(o.states_csv[i]);
    std::string cell;
    for (long c = 0; c <= col; ++c) std::getline(row, cell, ',');
    values.push_back(std::stoi(cell));
  }
  return values;
}

}  // namespace

TEST_CASE("phat-bot: eight foot-bots assemble three to the hand-bot, one per slot", "[phatbot]") {
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const Outcome o = RunExperiment("experiments/assembly.xml", seed);
    INFO("seed " << seed << ", " << o.ticks << " ticks");
    CHECK(o.results.at("assembled") == 1);
    CHECK(o.results.at("attached") == 3);
    CHECK(o.results.at("left") == 1);
    CHECK(o.results.at("back") == 1);
    CHECK(o.results.at("right") == 1);
    CHECK(o.results.at("too_close") == 0);
    CHECK(o.results.at("footbot_grips") == 0);
    CHECK(o.results.at("max_per_slot") == 1);
    // Each robot's machine names the slot it holds.
    CHECK(o.results.at("roles_correct") == 3);
    REQUIRE(o.results.count("ticks_to_assemble"));
    // It stops one tick after assembling.
    CHECK(o.ticks == static_cast<std::uint64_t>(o.results.at("ticks_to_assemble")) + 1);
    // The swarm-level view: all eight explore at first, three are gripped at the end, and the
    // populations always add up to eight.
    const auto explore = Column(o, "explore"), approach = Column(o, "approach"), gripped = Column(o, "gripped");
    CHECK(explore.front() == 8);
    CHECK(gripped.back() == 3);
    CHECK(explore.size() == o.ticks + 1);
    bool sums = true;
    for (std::size_t t = 0; t < explore.size(); ++t) sums = sums && explore[t] + approach[t] + gripped[t] == 8;
    CHECK(sums);
    CHECK(*std::max_element(approach.begin(), approach.end()) >= 1);
  }
}

TEST_CASE("phat-bot: pushing and pulling both reach the end of the corridor", "[phatbot]") {
  for (const char* strategy : {"push", "pull"}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      const Outcome o = RunExperiment(std::string("experiments/phatbot_") + strategy + ".xml", seed);
      INFO(strategy << ", seed " << seed << ", " << o.ticks << " ticks");
      CHECK(o.results.at("reached") == 1);
      CHECK(o.results.at("timed_out") == 0);
      CHECK(o.results.at("ticks_to_goal") == static_cast<double>(o.ticks));
      CHECK(o.ticks < 3000);
      // It stayed one phat-bot of three, and got round the obstacles by avoiding them.
      CHECK(o.results.at("attached") == 3);
      const auto avoid = Column(o, "avoid"), left = Column(o, "avoid_induced_left"),
                 right = Column(o, "avoid_induced_right"), phototaxis = Column(o, "phototaxis");
      CHECK(*std::max_element(avoid.begin(), avoid.end()) >= 1);
      CHECK(*std::max_element(left.begin(), left.end()) + *std::max_element(right.begin(), right.end()) >= 1);
      CHECK(phototaxis.back() + avoid.back() + left.back() + right.back() == 3);
    }
  }
}

namespace {

// The index of robot `id` among the simulation's robots (as in its state changes).
std::size_t RobotIndex(const sim::Simulation& s, const std::string& id) {
  const auto& robots = s.GetSpace().Robots();
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (robots[i]->Id() == id) return i;
  FAIL("no robot " << id);
  return 0;
}

// Steps `s` to its end, calling `each` after every tick with the state (name) of every robot's
// machine `machine` (empty until its first change: the start state).
template <typename F>
void RunTracking(sim::Simulation& s, const std::string& machine, F&& each) {
  std::vector<std::string> state(s.GetSpace().Robots().size());
  while (!s.IsFinished()) {
    s.Step();
    for (const auto& c : s.StateChanges())
      if (c.change.machine == machine) state[c.robot] = c.change.to;
    each(state);
  }
}

bool ShowsColour(const sim::Entity& robot, Color c) {
  bool any = false;
  for (const auto& led : robot.leds->leds) any = any || led.color == c;
  return any;
}

}  // namespace

TEST_CASE("phat-bot: in the corridor, the thesis's colours: left robot white, right robot cyan, back relays",
          "[phatbot][colours]") {
  for (const char* strategy : {"push", "pull"}) {
    for (std::uint64_t seed : {1, 2}) {
      auto doc = ConfigDocument::LoadFile(std::string("experiments/phatbot_") + strategy + ".xml");
      doc.ApplyOverride("loop_functions/@states_file=" + TempPath(std::string(strategy) + "_colours.csv").string());
      // Without wheel noise, a wheel told to stand still stands still.
      doc.ApplyOverride("controllers/footbot_phatbot_controller/actuators/differential_steering/@noise_std_dev=0");
      sim::RunOptions options;
      options.seed = seed;
      sim::Simulation s;
      s.Load(doc, WithTestOutputs(options));
      const std::size_t left = RobotIndex(s, "fb_left"), back = RobotIndex(s, "fb_back"), right = RobotIndex(s, "fb_right");
      const auto& robots = s.GetSpace().Robots();
      int avoid_ticks[3] = {0, 0, 0}, relay_ticks = 0;
      bool colours_right = true, relay_right = true, back_still = true;
      RunTracking(s, strategy, [&](const std::vector<std::string>& state) {
        // Avoiding, a side robot shows its side's colour and never the other.
        if (state[left] == "avoid") {
          ++avoid_ticks[0];
          colours_right = colours_right && ShowsColour(*robots[left], Color::White()) && !ShowsColour(*robots[left], Color::Cyan());
        }
        if (state[right] == "avoid") {
          ++avoid_ticks[2];
          colours_right = colours_right && ShowsColour(*robots[right], Color::Cyan()) && !ShowsColour(*robots[right], Color::White());
        }
        // The back robot relays: cyan in avoid_induced_left, white in avoid_induced_right, and
        // applies no wheel motion while avoiding or relaying.
        if (state[back] == "avoid_induced_left" || state[back] == "avoid_induced_right") {
          ++relay_ticks;
          const bool l = state[back] == "avoid_induced_left";
          relay_right = relay_right && ShowsColour(*robots[back], l ? Color::Cyan() : Color::White()) &&
                        !ShowsColour(*robots[back], l ? Color::White() : Color::Cyan());
        }
        if (state[back] == "avoid") ++avoid_ticks[1];
        if (!state[back].empty() && state[back] != "phototaxis")
          back_still = back_still && robots[back]->wheels->left_cm_s == 0.0 && robots[back]->wheels->right_cm_s == 0.0;
      });
      INFO(strategy << ", seed " << seed << ": avoid ticks left " << avoid_ticks[0] << ", back " << avoid_ticks[1]
                    << ", right " << avoid_ticks[2] << "; back relaying " << relay_ticks);
      CHECK(colours_right);
      CHECK(relay_right);
      CHECK(back_still);
      CHECK(avoid_ticks[0] + avoid_ticks[1] + avoid_ticks[2] > 0);
      CHECK(relay_ticks > 0);
      s.Finish();
    }
  }
}

TEST_CASE("phat-bot: the compound moves at its foot-bots' speed, not diluted by the hand-bot", "[phatbot]") {
  // Pushing to the light before the first obstacle (x = 1.45 m): the three foot-bots drive at
  // 10 cm/s towards it; the phat-bot goes at about that (the hand-bot's zero counted, it would
  // go at 7.5 cm/s).
  auto doc = ConfigDocument::LoadFile("experiments/phatbot_push.xml");
  doc.ApplyOverride("loop_functions/@states_file=" + TempPath("speed.csv").string());
  sim::Simulation s;
  s.Load(doc, WithTestOutputs({}));
  const sim::Entity& hb = *s.GetSpace().Find("hb0");
  double x40 = 0, x70 = 0;
  for (int t = 1; t <= 70; ++t) {
    s.Step();
    if (t == 40) x40 = hb.body.position.x();
    if (t == 70) x70 = hb.body.position.x();
  }
  const double speed_cm_s = (x70 - x40) / 3.0 * 100.0;
  INFO("hand-bot from x = " << x40 << " to " << x70 << " in 3 s: " << speed_cm_s << " cm/s");
  CHECK(speed_cm_s > 9.0);
  CHECK(speed_cm_s <= 10.5);
  s.Finish();
}

TEST_CASE("phat-bot: pushing, the hand-bot's cue fires whenever a gripper passes an obstacle within reach",
          "[phatbot][handbot_push_cue]") {
  namespace hb = plugins::handbot;
  int fires = 0, passes = 0;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    auto doc = ConfigDocument::LoadFile("experiments/phatbot_push.xml");
    doc.ApplyOverride("loop_functions/@states_file=" + TempPath("cue.csv").string());
    sim::RunOptions options;
    options.seed = seed;
    sim::Simulation s;
    s.Load(doc, WithTestOutputs(options));
    const sim::Entity& handbot = *s.GetSpace().Find("hb0");
    const std::size_t h = RobotIndex(s, "hb0");
    // Is a box (wall or obstacle) within 0.09 m of a gripper's rim along one of the rays the cue
    // considers (all but the three that look down at the side foot-bot)? The arms stand at 90
    // degrees (the cue's aperture), the head unturned: each gripper 0.04 + 0.16 m to its side,
    // 0.24 m up. (The sensor reads > 0.05 when d < 0.095 m.)
    auto obstacle_within_reach = [&] {
      for (int side = 0; side < 2; ++side) {
        const math::Radians heading = handbot.body.yaw + math::Radians(side == 0 ? math::kPi / 2 : -math::kPi / 2);
        const math::Vector2 c2 = handbot.body.position.head<2>() + math::FromPolar(hb::kArmSideOffset + hb::kArmLength, heading);
        const math::Vector3 centre(c2.x(), c2.y(), handbot.body.position.z() + hb::kHeadHeight);
        const math::Vector3 left(-heading.Sin(), heading.Cos(), 0.0), up(0, 0, 1);
        for (int j = 0; j < 12; ++j) {
          if (j == 8 || j == 9 || j == 10) continue;
          const math::Radians a(j * math::kPi / 6);
          const math::Vector3 dir = a.Cos() * left + a.Sin() * up;
          std::uint32_t hit = 0;
          const double d = s.GetSpace().CastRay3D(centre + hb::kGripperRadius * dir, dir, 0.09,
                                                   static_cast<std::uint32_t>(handbot.Index()), &hit);
          if (d < 0.09 && s.GetSpace().Entities()[hit]->Type() == "box") return true;
        }
      }
      return false;
    };
    bool within = false, missed = false;
    int run_passes = 0;
    RunTracking(s, "handbot_push_cue", [&](const std::vector<std::string>& state) {
      // What the sensors read in this tick was the world at the end of the last one.
      const bool cue = !state[h].empty() && state[h] != "quiet";
      if (within && !cue) missed = true;
      const bool now = obstacle_within_reach();
      if (now && !within) ++run_passes;
      within = now;
    });
    const auto results = s.GetLoopFunctions()->Results();
    INFO("seed " << seed << ": " << run_passes << " passes, " << results.at("cue_fires") << " cue fires");
    CHECK_FALSE(missed);
    CHECK(results.at("cue_fires") >= (run_passes > 0 ? 1 : 0));
    fires += static_cast<int>(results.at("cue_fires"));
    passes += run_passes;
    s.Finish();
  }
  // It does fire in the corridor.
  CHECK(passes > 0);
  CHECK(fires >= passes);
}

TEST_CASE("phat-bot race: push and pull in one corridor, each strategy's ticks as results", "[phatbot][race]") {
  for (std::uint64_t seed : {2, 3}) {
    auto doc = ConfigDocument::LoadFile("experiments/phatbot_race.xml");
    sim::RunOptions options;
    options.seed = seed;
    sim::Simulation s;
    s.Load(doc, options);
    while (!s.IsFinished()) s.Step();
    const auto r = s.GetLoopFunctions()->Results();
    INFO("seed " << seed << ": push " << r.at("push_ticks") << ", pull " << r.at("pull_ticks") << " ticks");
    for (const char* key : {"push_ticks", "pull_ticks", "push_timed_out", "pull_timed_out", "push_reached",
                            "pull_reached", "push_cue_fires", "all_reached"})
      CHECK(r.count(key) == 1);
    // Both arrive; the run ends with the later one.
    CHECK(r.at("all_reached") == 1);
    CHECK(r.at("push_timed_out") == 0);
    CHECK(r.at("pull_timed_out") == 0);
    CHECK(static_cast<double>(s.Tick()) == std::max(r.at("push_ticks"), r.at("pull_ticks")));
    CHECK(r.at("push_attached") == 3);
    CHECK(r.at("pull_attached") == 3);
    s.Finish();
  }
  // A time-out: the tick count is the run's length, the flag set.
  auto doc = ConfigDocument::LoadFile("experiments/phatbot_race.xml");
  doc.ApplyOverride("framework/experiment/@length=20");
  sim::Simulation s;
  s.Load(doc);
  while (!s.IsFinished()) s.Step();
  const auto r = s.GetLoopFunctions()->Results();
  CHECK(r.at("push_timed_out") == 1);
  CHECK(r.at("pull_timed_out") == 1);
  CHECK(r.at("push_ticks") == 200);
  CHECK(r.at("all_reached") == 0);
  s.Finish();
}

TEST_CASE("phat-bot race loop functions: bad race lists are errors naming the attribute", "[phatbot][race]") {
  for (auto [value, message] : {std::pair{"push:hb_push pull", "expected name:hand-bot pairs"},
                                std::pair{"push:hb_push push:hb_pull", "the name \"push\" is given twice"},
                                std::pair{"push:push_left", "expected the id of a hand-bot, found \"push_left\""}}) {
    auto doc = ConfigDocument::LoadFile("experiments/phatbot_race.xml");
    doc.ApplyOverride(std::string("loop_functions/@race=") + value);
    sim::Simulation s;
    try {
      s.Load(doc);
      FAIL("expected loading to fail for " << value);
    } catch (const InputError& e) {
      CHECK_THAT(std::string(e.what()), ContainsSubstring("race") && ContainsSubstring(message) &&
                                            ContainsSubstring("phatbot_race.xml"));
    }
  }
}

TEST_CASE("phat-bot: assembly with the response-threshold approach assembles too", "[phatbot][response_threshold]") {
  for (std::uint64_t seed : {1, 2}) {
    const Outcome o = RunExperiment("experiments/assembly_response_threshold.xml", seed);
    INFO("seed " << seed << ", " << o.ticks << " ticks");
    CHECK(o.results.at("assembled") == 1);
    CHECK(o.results.at("max_per_slot") == 1);
    CHECK(o.results.at("roles_correct") == 3);
  }
}

TEST_CASE("phat-bot: the whole task, from scattered robots to the end of the corridor", "[phatbot]") {
  const Outcome o = RunExperiment("experiments/assemble_and_move.xml", 1);
  INFO(o.ticks << " ticks");
  CHECK(o.results.at("reached") == 1);
  CHECK(o.results.at("max_per_slot") == 1);
  CHECK(o.results.at("attached") >= 2);
}

TEST_CASE("phat-bot loop functions: a wrong hand-bot id is an error naming the attribute", "[phatbot]") {
  auto doc = ConfigDocument::LoadFile("experiments/assembly.xml");
  doc.ApplyOverride("loop_functions/@handbot=fb0");
  sim::Simulation s;
  try {
    s.Load(doc, WithTestOutputs({}));
    FAIL("expected loading to fail");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), ContainsSubstring("handbot") && ContainsSubstring("expected the id of a hand-bot") &&
                                          ContainsSubstring("assembly.xml"));
  }
}
