// The hand-bot's and the eye-bot's robot states (behavioral toolkit) on the simulated devices,
// and ode's gripper links.
#include <catch2/catch_approx.hpp>

#include "common/robots/eyebot/ci_eyebot_state.h"
#include "common/robots/handbot/ci_handbot_state.h"
#include "integration/heterogeneous/heterogeneous_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using Catch::Approx;

TEST_CASE("a hand-bot state reads the joints and the rope and commands the arms' extensions") {
  Experiment e;
  e.controllers = R"(<controllers><handbot_climb_controller id="hc" library="libheterogeneous_controllers">
<actuators><handbot_rope_launcher/><handbot_arms/><leds/></actuators>
<sensors><handbot_rope_launcher/><handbot_arms/></sensors>
<params climb_height="0.3" climb_speed="0.1"/></handbot_climb_controller></controllers>)";
  e.arena_attributes = R"(size="4,4,2" center="0,0,1")";
  e.arena = R"(<hand-bot id="hb0"><body position="0,0,0"/><controller config="hc"/></hand-bot>)";
  e.engines = R"(<physics_engines><ode id="ode"/></physics_engines>)";
  auto s = Load(e.Text());
  CCI_HandBotState state(FindMutable(*s, "hb0").controllable->Controller());
  CHECK(state.Has(CCI_HandBotState::Device::kArmsSensor));
  CHECK(state.Has(CCI_HandBotState::Device::kRopeSensor));
  CHECK_FALSE(state.Has(CCI_HandBotState::Device::kGrippers));
  state.ReadState();
  state.SetArms({math::Radians(0.2), math::Radians(0.4), math::Radians(0.4), 0.08, 0.02});
  state.ApplyState();
  for (int i = 0; i < 60; ++i) s->Step();
  state.ReadState();
  CHECK(state.GetArms().head_rotation.Value() == Approx(0.2));
  CHECK(state.GetArms().left_extension_m == Approx(0.08));
  CHECK(state.GetArms().right_extension_m == Approx(0.02));
  CHECK(state.GetRope().state == CCI_HandBotRopeLauncherSensor::State::kAttached);
  CHECK(state.GetRope().climbed_m == Approx(0.3).margin(0.006));
}

TEST_CASE("an eye-bot state flies by velocity and turns its distance scanner on") {
  Experiment e;
  e.controllers = R"(<controllers><eyebot_mark_waypoint_controller id="ec" library="libheterogeneous_controllers">
<actuators><eyebot_flight/><eyebot_ceiling_attachment/><eyebot_rgb_light/><eyebot_distance_scanner/></actuators>
<sensors><positioning/><eyebot_ceiling_attachment/><eyebot_altitude/><eyebot_distance_scanner/></sensors>
<params waypoints="0,0,0.8" attach="false" settle_ticks="1" tolerance="0.5"/></eyebot_mark_waypoint_controller></controllers>)";
  e.arena_attributes = R"(size="4,4,2" center="0,0,1")";
  e.arena = R"(<eye-bot id="eb0"><body position="0,0,0.8"/><controller config="ec"/></eye-bot>)";
  e.engines = R"(<physics_engines><pointmass3d id="flight"/></physics_engines>)";
  auto s = Load(e.Text());
  s->Step();  // the controller reaches its mark phase at once: it no longer steers
  CCI_EyeBotState state(FindMutable(*s, "eb0").controllable->Controller());
  REQUIRE(state.Has(CCI_EyeBotState::Device::kDistanceScannerActuator));
  REQUIRE(state.Has(CCI_EyeBotState::Device::kPositioning));
  state.ReadState();
  CHECK(state.GetDistanceScannerReadings().empty());  // off
  state.SetFlightVelocity(math::Vector3(0.2, 0, 0), math::Radians(0));
  state.SetDistanceScanner({true, 60.0});
  state.ApplyState();
  for (int i = 0; i < 50; ++i) s->Step();
  state.ReadState();
  // 0.2 m/s, the stability model's velocity lagging (velocity gain 3 /s: 0.3 of the error is
  // made up per tick): x = 0.1 sum of the trapezoids of v_n = 0.2 (1 - 0.7^n), over the 49
  // ticks the positioning sensor has seen (its reading is from the sense phase of tick 51).
  double x = 0.0;
  for (int n = 0; n < 49; ++n) x += 0.05 * 0.2 * ((1 - std::pow(0.7, n)) + (1 - std::pow(0.7, n + 1)));
  CHECK(state.GetPositioning().position_m.x() == Approx(x).margin(1e-9));
  CHECK(state.GetPositioning().position_m.z() == Approx(0.8).margin(1e-9));
  CHECK(state.GetAltitude() == Approx(0.8).margin(1e-9));
  CHECK(!state.GetDistanceScannerReadings().empty());
}

TEST_CASE("an ode foot-bot gripping a box pulls it along: a fixed joint") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsController("back", -8, -8) + "</controllers>";
  e.arena = R"(<box id="box" size="0.2,0.2,0.15" movable="true" mass="0.5"><body position="0.2,0,0"/></box>
<foot-bot id="fb0"><body position="0,0,0"/><controller config="back"/></foot-bot>)";
  e.engines = R"(<physics_engines><ode id="ode"/></physics_engines>)";
  auto s = Load(e.Text());
  sim::Entity& fb = FindMutable(*s, "fb0");
  sim::Entity& box = FindMutable(*s, "box");
  fb.FindPart<sim::GripperLinkPart>()->gripped = &box;
  const double gap = box.body.position.x() - fb.body.position.x();
  for (int i = 0; i < 50; ++i) s->Step();
  CHECK(fb.body.position.x() == Approx(-0.4).margin(0.01));
  CHECK(box.body.position.x() - fb.body.position.x() == Approx(gap).margin(0.002));
  // Released, the robot goes on alone.
  fb.FindPart<sim::GripperLinkPart>()->gripped = nullptr;
  const double left_at = box.body.position.x();
  for (int i = 0; i < 20; ++i) s->Step();
  CHECK(box.body.position.x() == Approx(left_at).margin(0.005));
  CHECK(fb.body.position.x() < left_at - gap - 0.1);
}
