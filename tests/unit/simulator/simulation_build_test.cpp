// Simulation's public build API: a small simulation built in code (no experiment file), the same
// as loading the equivalent file; the build order enforced; input errors as InputErrors.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <memory>
#include <string>

#include "common/configuration/config_node.h"
#include "simulator/simulation.h"

#ifndef SWARMANOID_TEST_PLUGIN_DIR
#define SWARMANOID_TEST_PLUGIN_DIR ""
#endif

using namespace swarmanoid;
using namespace swarmanoid::sim;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;

namespace {

// Two foot-bots driving at fixed wheel speeds (the test plugins' test_wheels_controller) in a
// kinematics2d engine, with a wall: built step by step as Load would.
struct Built {
  Simulation sim;
  ConfigDocument params = ConfigDocument::Parse(R"(<c><params left="10" right="6"/></c>)", "code");

  Built() {
    sim.Loader().LoadCorePlugins();
    sim.Loader().Load("libtest_controllers", SWARMANOID_TEST_PLUGIN_DIR);
    sim.SetFramework({.ticks_per_second = 10, .max_ticks = 20, .seed = 7});
    sim.SetArena(math::Vector3(3, 3, 1), math::Vector3(0, 0, 0.5));
    auto wall = sim.MakeEntity("box", "wall", Box().Root());
    wall->body.position = math::Vector3(0, 1.2, 0);
    sim.AddEntity(std::move(wall));
    for (int i = 0; i < 2; ++i) {
      auto robot = sim.MakeEntity("foot-bot", "fb" + std::to_string(i));
      robot->body.position = math::Vector3(-0.5 + i, 0, 0);
      sim.AddEntity(std::move(robot));
    }
    PhysicsEngine& engine = sim.AddEngine(sim.Registry().Create<PhysicsEngine>("physics_engine", "kinematics2d"), "k2d");
    for (Entity* robot : sim.GetSpace().Robots()) sim.AssignEngine(*robot, engine);
    for (Entity* robot : sim.GetSpace().Robots()) {
      sim.AddActuator(*robot, "differential_steering",
                      sim.Registry().Create<SimulatedActuator>("actuator", "differential_steering:default"));
      sim.HostController(*robot, sim.Registry().Create<CCI_Controller>("controller", "test_wheels_controller"),
                         "controller 'wc'")
          .Init(params.Root());
    }
    sim.Start();
  }
  static ConfigDocument Box() { return ConfigDocument::Parse(R"(<box size="2,0.1,0.3"/>)", "code"); }
};

const std::string kSameAsFile = R"(<swarmanoid-configuration>
<framework><experiment length="2" ticks_per_second="10" random_seed="7"/></framework>
<controllers><test_wheels_controller id="wc" library=")" + std::string(SWARMANOID_TEST_PLUGIN_DIR) + R"(/libtest_controllers.so">
  <actuators><differential_steering/></actuators><params left="10" right="6"/>
</test_wheels_controller></controllers>
<arena size="3,3,1" center="0,0,0.5">
  <box id="wall" size="2,0.1,0.3"><body position="0,1.2,0"/></box>
  <foot-bot id="fb0"><body position="-0.5,0,0"/><controller config="wc"/></foot-bot>
  <foot-bot id="fb1"><body position="0.5,0,0"/><controller config="wc"/></foot-bot>
</arena>
<physics_engines><kinematics2d id="k2d"/></physics_engines>
</swarmanoid-configuration>)";

}  // namespace

TEST_CASE("simulation: built in code, it runs as the same experiment loaded from a file", "[simulation]") {
  Built built;
  Simulation& code = built.sim;
  CHECK(code.Started());
  CHECK(code.Tick() == 0);
  code.Run();
  CHECK(code.Tick() == 20);

  Simulation file;
  file.Load(ConfigDocument::Parse(kSameAsFile, "same.xml"));
  file.Run();
  REQUIRE(file.GetSpace().Robots().size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const Entity& a = *code.GetSpace().Robots()[i];
    const Entity& b = *file.GetSpace().Robots()[i];
    CHECK(a.Id() == b.Id());
    CHECK(a.body.position == b.body.position);
    CHECK(a.body.yaw.Value() == b.body.yaw.Value());
  }
  // The robots turned left on an arc (right wheel slower is a right turn: 10 left, 6 right).
  CHECK(code.GetSpace().Robots()[0]->body.yaw.Value() < 0);
  CHECK(code.GetSpace().Robots()[0]->controllable->host->Label() == "controller 'wc'");
}

TEST_CASE("simulation: the build order is enforced", "[simulation]") {
  Built built;
  Simulation& sim = built.sim;
  CHECK_THROWS_AS(sim.AddEntity(sim.MakeEntity("box", "late", Built::Box().Root())), LogicError);
  CHECK_THROWS_AS(sim.SetArena(math::Vector3(1, 1, 1), math::Vector3(0, 0, 0.5)), LogicError);
  CHECK_THROWS_AS(sim.Start(), LogicError);

  Simulation fresh;
  CHECK_THROWS_WITH(fresh.Step(), ContainsSubstring("Step before Start"));
}

TEST_CASE("simulation: input errors of the build API", "[simulation]") {
  Simulation sim;
  sim.Loader().LoadCorePlugins();
  CHECK_THROWS_WITH(sim.SetFramework({.ticks_per_second = 0}), ContainsSubstring("expected ticks per second in (0, 1000000]"));
  sim.SetArena(math::Vector3(2, 2, 1), math::Vector3(0, 0, 0.5));
  CHECK_THROWS_WITH(sim.MakeEntity("foot_bot", "x"), ContainsSubstring("no entity named 'foot_bot' is registered; did you mean 'foot-bot'?"));
  auto a = sim.MakeEntity("foot-bot", "a");
  sim.AddEntity(std::move(a));
  auto b = sim.MakeEntity("foot-bot", "b");
  b->body.position = math::Vector3(0.1, 0, 0);
  CHECK_THROWS_WITH(sim.AddEntity(std::move(b)), Equals("'b' at (0.1, 0, 0) overlaps 'a': move it or the other body"));
  auto out = sim.MakeEntity("foot-bot", "out");
  out->body.position = math::Vector3(0.95, 0, 0);
  CHECK_THROWS_WITH(sim.AddEntity(std::move(out)), ContainsSubstring("'out' at (0.95, 0, 0) is outside the arena"));
  CHECK_THROWS_WITH(sim.AddEntity(sim.MakeEntity("foot-bot", "a")), Equals("duplicate id 'a'"));
  // A movable entity nobody moves is refused when the world closes.
  CHECK_THROWS_WITH(sim.Start(), ContainsSubstring("'a' (foot-bot) is movable but belongs to no physics engine"));
}

TEST_CASE("simulation: loop functions' Init errors are wrapped; a medium is added by name", "[simulation]") {
  Simulation sim;
  sim.Loader().LoadCorePlugins();
  sim.Loader().Load("libtest_loop_functions", SWARMANOID_TEST_PLUGIN_DIR);
  sim.SetArena(math::Vector3(2, 2, 1), math::Vector3(0, 0, 0.5));
  sim.AddMedium(sim.Registry().Create<Medium>("medium", "range_and_bearing"), "rab");
  CHECK(sim.FindMedium("rab") != nullptr);
  const auto names = sim.Registry().Names("loop_functions");
  REQUIRE_FALSE(names.empty());
  auto doc = ConfigDocument::Parse(R"(<loop_functions label="test_throwing_loop_functions" where="init"/>)", "lf.xml");
  CHECK_THROWS_WITH(
      sim.SetLoopFunctions(sim.Registry().Create<LoopFunctions>("loop_functions", "test_throwing_loop_functions"), doc.Root()),
      ContainsSubstring("lf.xml:1: <loop_functions>: the loop functions' Init failed"));
}

TEST_CASE("simulation: a front end's frame request goes to a visualization that draws frames", "[simulation]") {
  Simulation sim;
  sim.Loader().LoadCorePlugins();
  FrameRequest frame;
  frame.visualization = "text";
  frame.file = "x.png";
  auto text = sim.Registry().Create<Visualization>("visualization", "text");
  CHECK_THROWS_WITH(text->RequestFrame(frame), Equals("the text visualization draws no frames"));
  // Through the loader: RunOptions::frame, by the visualization's name.
  RunOptions options;
  options.frame = frame;
  options.frame->visualization = "texts";
  Simulation loading;
  CHECK_THROWS_WITH(loading.Load(ConfigDocument::Parse(kSameAsFile, "same.xml"), options),
                    ContainsSubstring("no visualization named 'texts' is registered; did you mean 'text'?"));
}
