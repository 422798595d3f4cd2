// Loop functions that add entities in their Init (Simulation::AddEntityElement): the robots they
// add get an engine, their devices and their controller, as the file's own; the index and the
// placement checks see them, a light they add is sensed; Reset removes them and the loop
// functions' Init adds them again; a fault names the element; adding during the run is refused.
#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <string>

#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "integration/harness.h"
#include "simulator/entity.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using Catch::Matchers::ContainsSubstring;

namespace {

const std::string kPlugins = SWARMANOID_TEST_PLUGIN_DIR;

// fb0 from the file; the loop functions add late0 (mirrored to fb0 across x = 0, running the
// same controller) and whatever `added` holds.
std::string AddingExperiment(const std::string& added, const std::string& lf_attributes = "") {
  return R"(<swarmanoid-configuration>
<framework><experiment length="3" ticks_per_second="10" random_seed="3"/></framework>
<controllers><test_wheels_controller id="wc" library=")" + kPlugins + R"(/libtest_controllers.so">
  <actuators><differential_steering/></actuators><params left="10" right="6"/>
</test_wheels_controller>
<test_wheels_controller id="lc" library=")" + kPlugins + R"(/libtest_controllers.so">
  <actuators><differential_steering/></actuators><sensors><footbot_light/></sensors>
</test_wheels_controller></controllers>
<loop_functions library=")" + kPlugins + R"(/libtest_loop_functions.so" label="test_adding_loop_functions" )" +
         lf_attributes + R"(>
  <foot-bot id="late0"><body position="0.5,-0.5,0"/><controller config="wc"/></foot-bot>
  )" + added + R"(
</loop_functions>
<arena size="3,3,1" center="0,0,0.5">
  <foot-bot id="fb0"><body position="-0.5,-0.5,0"/><controller config="wc"/></foot-bot>
</arena>
<physics_engines><kinematics2d id="k2d"/></physics_engines>
</swarmanoid-configuration>)";
}

std::string Poses(const sim::Simulation& s) {
  std::string out;
  for (const auto& e : s.GetSpace().Entities())
    out += e->Id() + " " + std::to_string(e->body.position.x()) + " " + std::to_string(e->body.position.y()) + " " +
           std::to_string(e->body.yaw.Value()) + "\n";
  return out;
}

}  // namespace

TEST_CASE("loop functions: a robot added in Init runs with its engine, devices and controller", "[loop_functions]") {
  auto s = Load(AddingExperiment(R"(<box id="late_wall" size="0.1,1,0.3"><body position="1.2,0.5,0"/></box>)"));
  const sim::Space& space = s->GetSpace();
  REQUIRE(space.Robots().size() == 2);
  sim::Entity* late = space.Find("late0");
  REQUIRE(late != nullptr);
  CHECK(late->Index() == 1);  // after the file's own
  REQUIRE(late->controllable->host);
  CHECK(late->controllable->host->Label() == "controller 'wc'");
  CHECK(late->engine == s->Engines()[0].get());
  // The index knows the added wall: a placement there is refused.
  std::string with;
  CHECK(space.ShapeOverlaps(late->body.shape, math::Vector2(1.2, 0.5), math::Radians(0), UINT32_MAX, &with));
  CHECK(with == "late_wall");

  const sim::Entity& fb0 = *space.Find("fb0");
  const math::Vector3 fb0_start = fb0.body.position, late_start = late->body.position;
  s->Run();
  CHECK(s->Tick() == 30);
  // The same controller on the same ground: the same arc, one metre to the right.
  const math::Vector3 fb0_moved = fb0.body.position - fb0_start, late_moved = late->body.position - late_start;
  CHECK(fb0_moved.norm() > 0.1);
  CHECK((fb0_moved - late_moved).norm() < 1e-9);
  CHECK(late->body.yaw.Value() == fb0.body.yaw.Value());
}

TEST_CASE("loop functions: Reset removes what they added and their Init adds it again", "[loop_functions]") {
  auto s = Load(AddingExperiment(""));
  s->Run();
  const std::string first = Poses(*s);
  s->Reset(3);
  CHECK(s->GetSpace().Entities().size() == 2);
  CHECK(s->GetSpace().Robots().size() == 2);
  REQUIRE(s->GetSpace().Find("late0") != nullptr);
  CHECK(s->GetSpace().Find("late0")->body.position.x() == 0.5);
  s->Run();
  CHECK(Poses(*s) == first);
  // And as a fresh load.
  auto fresh = Load(AddingExperiment(""));
  fresh->Run();
  CHECK(Poses(*fresh) == first);
}

TEST_CASE("loop functions: an entity they add that does not fit is an error naming its element", "[loop_functions]") {
  // Onto fb0.
  CHECK_THAT(LoadError(AddingExperiment(R"(<foot-bot id="onto"><body position="-0.5,-0.5,0"/><controller config="wc"/></foot-bot>)")),
             ContainsSubstring("test.xml:11: <foot-bot>") && ContainsSubstring("overlaps 'fb0'"));
  CHECK_THAT(LoadError(AddingExperiment(R"(<foot-bot id="fb0"><body position="1,1,0"/><controller config="wc"/></foot-bot>)")),
             ContainsSubstring("duplicate id 'fb0'"));
  CHECK_THAT(LoadError(AddingExperiment(R"(<foot-bot id="x"><body position="1,1,0"/><controller config="nope"/></foot-bot>)")),
             ContainsSubstring("unknown controller config 'nope'"));
  // kinematics2d moves discs only.
  CHECK_THAT(LoadError(AddingExperiment(R"(<box id="crate" size="0.2,0.2,0.2" movable="true"><body position="1,1,0"/></box>)")),
             ContainsSubstring("no physics engine of the experiment can move 'crate' (box)"));
}

TEST_CASE("loop functions: adding an entity during the run is refused", "[loop_functions]") {
  auto s = Load(AddingExperiment("", R"(add_at="2")"));
  s->Step();
  CHECK_THROWS_WITH(s->Step(), ContainsSubstring("AddEntityElement is too late"));
}

TEST_CASE("loop functions: a light they add is seen by the light sensors", "[loop_functions]") {
  // late_eye (a light sensor) faces a light the loop functions add 1 m ahead of it at its ring's
  // height: 1 / (1 + 1) = 0.5 times the cosine on its front sensors.
  auto s = Load(AddingExperiment(R"(<foot-bot id="late_eye"><body position="-1,1,0"/><controller config="lc"/></foot-bot>
  <light id="late_sun" intensity="1"><body position="0,1,0.12"/></light>)"));
  s->Step();
  const sim::Entity& eye = *s->GetSpace().Find("late_eye");
  const auto* light = dynamic_cast<const CCI_FootBotLightSensor*>(&eye.controllable->sensors.at(0)->Interface());
  REQUIRE(light != nullptr);
  CHECK(light->GetReadings()[0].value == Catch::Approx(0.5 * std::cos(7.5 * math::kPi / 180)).margin(1e-12));
}
