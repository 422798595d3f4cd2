// The Lua API: the sandbox, per-robot isolation, the robot's random stream, the toolkit from a
// script (behaviors, state copies, the FSM), the assembly explore/approach script with the
// omnidirectional camera, and the hand-bot's and eye-bot's robot tables.
#include <catch2/catch_approx.hpp>

#include <cstdio>

#include "integration/lua/lua_test_helpers.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::lua;
using Catch::Approx;

namespace {

std::string Format17(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

TEST_CASE("a script reaches no file, process or bytecode, and math.random is the robot's") {
  LogCapture log;
  auto s = Load(LuaExperiment(kScripts + "sandbox.lua", "", 2).Text());
  for (int t = 0; t < 3; ++t) s->Step();
  CHECK_THAT(log.Text(), ContainsSubstring("[fb0] sandbox ok\tfb0"));
  CHECK_THAT(log.Text(), ContainsSubstring("[fb1] sandbox ok\tfb1"));
}

TEST_CASE("each robot has its own Lua state: globals are not shared") {
  LogCapture log;
  auto s = Load(LuaExperiment(kScripts + "isolation.lua", "", 3).Text());
  for (int t = 0; t < 4; ++t) s->Step();
  CHECK_THAT(log.Text(), ContainsSubstring("[fb0] count=3 marker=fb0 was here"));
  CHECK_THAT(log.Text(), ContainsSubstring("[fb1] count=3 marker=nil"));
  CHECK_THAT(log.Text(), ContainsSubstring("[fb2] count=3 marker=nil"));
}

TEST_CASE("robot.random and math.random draw from the robot's controller stream, in order") {
  LogCapture log;
  auto s = Load(LuaExperiment(kScripts + "random.lua", "", 2).Text());
  s->Step();
  for (const std::string id : {"fb0", "fb1"}) {
    // The stream the simulator gives the controller: (experiment seed, "<id>/controller").
    RandomStream r(s->Seed(), id + "/controller");
    const std::string init = Format17(r.Uniform01());
    const std::string first = Format17(r.Uniform(2, 4));
    const std::string second = std::to_string(r.UniformInt(1, 1000));
    const std::string third = Format17(r.Uniform01());
    CHECK_THAT(log.Text(), ContainsSubstring("[" + id + "] init " + init));
    CHECK_THAT(log.Text(), ContainsSubstring("[" + id + "] step " + first + " " + second + " " + third));
  }
}

TEST_CASE("params holds numbers, booleans and strings") {
  LogCapture log;
  Load(LuaExperiment(kScripts + "params.lua", R"(a="3" b="0.5" c="true" d="hello")").Text());
  CHECK_THAT(log.Text(), ContainsSubstring("params integer float boolean string nil"));
}

TEST_CASE("the utilities of the plugin registry from a script: functions, objects, their errors") {
  LogCapture log;
  Load(LuaExperiment(kScripts + "utilities.lua").Text());
  CHECK_THAT(log.Text(), ContainsSubstring("[fb0] utilities ok"));
}

TEST_CASE("the toolkit from a script: behaviors, state copies, reports, the FSM") {
  LogCapture log;
  auto s = Load(LuaExperiment(kScripts + "toolkit.lua").Text());
  // The script's machine is reported in its start state before any transition (what viewers
  // show at tick 0), and in its new state after one.
  const auto current = [&](const std::string& machine) {
    std::vector<CCI_Controller::MachineState> states;
    s->GetSpace().Find("fb0")->controllable->Controller().CurrentStates(states);
    for (const auto& m : states)
      if (m.machine == machine) return m.state;
    return std::string("(none)");
  };
  CHECK(current("counter") == "even");
  for (int t = 0; t < 5; ++t) s->Step();
  CHECK(current("counter") == "odd");
  CHECK_THAT(log.Text(), ContainsSubstring("[fb0] toolkit ok"));
  // state:set_leds("blue") reached the robot.
  const sim::Entity* fb0 = s->GetSpace().Find("fb0");
  REQUIRE(fb0->leds);
  CHECK(fb0->leds->leds.front().color == Color::Blue());
  // The machine's changes are recorded as the robot's.
  CHECK(s->StateChanges().size() == 1);
  if (!s->StateChanges().empty()) {
    const auto& c = s->StateChanges().front().change;
    CHECK(c.machine == "counter");
    CHECK(c.from == "even");
    CHECK(c.to == "odd");
    CHECK(c.label == "flip");
    CHECK(c.tick == 5);
  }
}

namespace {

// A foot-bot at the origin facing +x with an omnidirectional camera, running the assembly
// explore/approach script; lights (one-LED entities without a body) around it.
std::string AssemblyExperiment(const std::string& lights) {
  Experiment e;
  e.controllers = LuaControllers(
      kSource + "/user/controllers/assembly_explore_approach.lua", R"(slot_color="green" approach_speed="8")",
      R"(<footbot_proximity/><colored_blob_omnidirectional_camera range="3"/>)");
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0"/><controller config="lc"/></foot-bot>)" + lights;
  e.extra = R"(<media><led id="leds"/></media>)";
  return e.Text();
}

double DistanceTo(const sim::Simulation& s, const std::string& a, const std::string& b) {
  const auto& pa = s.GetSpace().Find(a)->body.position;
  const auto& pb = s.GetSpace().Find(b)->body.position;
  return (pa.head<2>() - pb.head<2>()).norm();
}

}  // namespace

TEST_CASE("the assembly script approaches a slot-coloured LED closer than any red one, LEDs red") {
  NoWarnings no_warnings;
  auto s = Load(AssemblyExperiment(
      R"(<light id="slot" color="green" intensity="0"><body position="0.9,0.6,0.1"/></light>)"
      R"(<light id="far_red" color="red" intensity="0"><body position="-1.5,-1.4,0.1"/></light>)"));
  const double start = DistanceTo(*s, "fb0", "slot");
  std::vector<std::string> transitions;
  for (int t = 0; t < 60; ++t) {
    s->Step();
    for (const auto& c : s->StateChanges())
      transitions.push_back(c.change.machine + ":" + c.change.from + ">" + c.change.to + "@" + std::to_string(c.change.tick));
  }
  REQUIRE_FALSE(transitions.empty());
  // The camera starts off: the first tick enables it, the second sees the blobs.
  CHECK(transitions.front() == "assembly:explore>approach@2");
  CHECK(transitions.size() == 1);
  CHECK(DistanceTo(*s, "fb0", "slot") < start - 0.25);
  const sim::Entity* fb0 = s->GetSpace().Find("fb0");
  CHECK(fb0->leds->leds.front().color == Color::Red());
  no_warnings.Check();
}

TEST_CASE("the assembly script keeps exploring while a red LED is closer than the slot colour") {
  auto s = Load(AssemblyExperiment(
      R"(<light id="slot" color="green" intensity="0"><body position="1.4,1.0,0.1"/></light>)"
      R"(<light id="near_red" color="red" intensity="0"><body position="0.5,-0.3,0.1"/></light>)"));
  for (int t = 0; t < 10; ++t) {
    s->Step();
    CHECK(s->StateChanges().empty());
  }
  CHECK(s->GetSpace().Find("fb0")->leds->leds.front().color == Color::Black());
}

TEST_CASE("a hand-bot's robot table: LEDs, arms, rope launcher") {
  LogCapture log;
  Experiment e;
  e.controllers = LuaControllers(kScripts + "handbot.lua", "", "<handbot_rope_launcher/><handbot_arms/>",
                                 "<leds/><handbot_arms/><handbot_rope_launcher/>");
  e.arena = R"(<hand-bot id="hb0"><body position="0,0,0"/><controller config="lc"/></hand-bot>)";
  e.engines = R"(<physics_engines><ode id="ode"><entities type="hand-bot"/></ode></physics_engines>)";
  auto s = Load(e.Text());
  for (int t = 0; t < 3; ++t) s->Step();
  CHECK_THAT(log.Text(), ContainsSubstring("[hb0] rope rewound hand-bot"));
  CHECK(s->GetSpace().Find("hb0")->leds->leds.front().color == Color::Blue());
}

TEST_CASE("a hand-bot's robot table: range and bearing, positioning (rows of its device table)") {
  LogCapture log;
  Experiment e;
  e.controllers = LuaControllers(kScripts + "handbot_rab.lua", "", "<range_and_bearing/><positioning/>",
                                 "<range_and_bearing/>");
  e.arena = R"(<hand-bot id="hb0"><body position="-0.5,0,0"/><controller config="lc"/></hand-bot>
               <hand-bot id="hb1"><body position="0.5,0,0"/><controller config="lc"/></hand-bot>)";
  e.engines = R"(<physics_engines><ode id="ode"><entities type="hand-bot"/></ode></physics_engines>)";
  e.extra = R"(<media><range_and_bearing id="rab"/></media>)";
  auto s = Load(e.Text());
  for (int t = 0; t < 3; ++t) s->Step();
  CHECK_THAT(log.Text(), ContainsSubstring("[hb0] heard 1 byte 20 at x -0.5"));
  CHECK_THAT(log.Text(), ContainsSubstring("[hb1] heard 1 byte 10 at x 0.5"));
}

TEST_CASE("an eye-bot's robot table: flight, light, altitude, positioning") {
  LogCapture log;
  Experiment e;
  e.controllers = LuaControllers(kScripts + "eyebot.lua", R"(x="0.5" y="-0.25" z="1")",
                                 "<positioning/><eyebot_altitude/>", "<eyebot_flight/><eyebot_rgb_light/>");
  e.arena_attributes = R"(size="4,4,3" center="0,0,1.5")";
  e.arena = R"(<eye-bot id="eb0"><body position="0,0,0"/><controller config="lc"/></eye-bot>)";
  e.engines = R"(<physics_engines><pointmass3d id="flight"><entities type="eye-bot"/></pointmass3d></physics_engines>)";
  auto s = Load(e.Text());
  for (int t = 0; t < 80; ++t) s->Step();
  CHECK_THAT(log.Text(), ContainsSubstring("[eb0] eye-bot at "));
  const auto& p = s->GetSpace().Find("eb0")->body.position;
  CHECK(p.z() == Approx(1.0).margin(0.05));
  CHECK(p.x() == Approx(0.5).margin(0.05));
  CHECK(p.y() == Approx(-0.25).margin(0.05));
}

TEST_CASE("wander.lua drives the foot-bots and lights their LEDs") {
  NoWarnings no_warnings;
  Experiment e = LuaExperiment(kSource + "/user/controllers/wander.lua", R"(speed="8")", 4);
  auto s = Load(e.Text());
  const math::Vector3 start = s->GetSpace().Find("fb0")->body.position;
  for (int t = 0; t < 50; ++t) s->Step();
  CHECK((s->GetSpace().Find("fb0")->body.position - start).norm() > 0.2);
  for (const auto* robot : s->GetSpace().Robots()) {
    const Color c = robot->leds->leds.front().color;
    CHECK((c == Color::Green() || c == Color::Red()));
  }
  no_warnings.Check();
}

TEST_CASE("experiments/lua_assembly.xml: foot-bots approach the green slots") {
  const std::string path = kSource + "/experiments/lua_assembly.xml";
  const std::string text = std::regex_replace(ReadFile(path), std::regex("<visualization>.*</visualization>"), "");
  auto s = Load(text, {}, path);
  int approaches = 0;
  for (int t = 0; t < 100; ++t) {
    s->Step();
    for (const auto& c : s->StateChanges())
      if (c.change.machine == "assembly" && c.change.to == "approach") ++approaches;
  }
  CHECK(approaches >= 1);
}

TEST_CASE("robot.rab sends a payload and receives the others' with range and bearing") {
  LogCapture log;
  Experiment e = LuaExperiment(kScripts + "rab.lua", "", 2);
  e.controllers = LuaControllers(kScripts + "rab.lua", "", "<range_and_bearing/>", "<range_and_bearing/>");
  e.extra = R"(<media><range_and_bearing id="rab"/></media>)";
  auto s = Load(e.Text());
  for (int t = 0; t < 3; ++t) s->Step();
  // fb0 is 0.5 m behind fb1 (both face +x): bearing pi in fb1's frame.
  CHECK_THAT(log.Text(), ContainsSubstring("[fb1] got 7 1 2 from 0.50 m at 3.14 rad"));
}

TEST_CASE("devices are ready in init(): a camera enabled there sees blobs from the first tick") {
  LogCapture log;
  Experiment e;
  e.controllers = LuaControllers(kScripts + "camera_in_init.lua", "",
                                 R"(<colored_blob_omnidirectional_camera range="3"/>)");
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0"/><controller config="lc"/></foot-bot>)"
            R"(<light id="red" color="red" intensity="0"><body position="0.8,0.3,0.1"/></light>)";
  e.extra = R"(<media><led id="leds"/></media>)";
  auto s = Load(e.Text());
  s->Step();
  CHECK(s->GetSpace().Find("fb0")->leds->leds.front().color == Color::Blue());
  s->Step();
  CHECK_THAT(log.Text(), ContainsSubstring("[fb0] tick 1 blobs 1"));
  CHECK_THAT(log.Text(), ContainsSubstring("[fb0] tick 2 blobs 1"));
}
