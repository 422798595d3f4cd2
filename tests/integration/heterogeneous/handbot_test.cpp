// The hand-bot: its rope in the ode engine (launch, attach, climb, hold, release), its arms and
// grippers, the proximity sensors in its grippers, its head camera.
#include <catch2/catch_approx.hpp>

#include "common/robots/handbot/ci_handbot_arms_actuator.h"
#include "common/robots/handbot/ci_handbot_gripper_proximity_sensor.h"
#include "common/robots/handbot/ci_handbot_grippers_actuator.h"
#include "common/robots/handbot/ci_handbot_head_camera_sensor.h"
#include "common/robots/handbot/ci_handbot_rope_launcher_actuator.h"
#include "integration/heterogeneous/heterogeneous_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using Catch::Approx;

namespace {

// A hand-bot at the origin under a 2 m ceiling, in ode, running the climb controller with
// `params`; `devices` adds sensors the test reads itself.
std::string Climbing(const std::string& params, const std::string& arena_size = "4,4,2",
                     const std::string& extra_arena = "", const std::string& extra_sensors = "",
                     const std::string& extra_actuators = "") {
  Experiment e;
  e.controllers = R"(<controllers>
<handbot_climb_controller id="hc" library="libheterogeneous_controllers">
<actuators><handbot_rope_launcher/><leds/>)" + extra_actuators + R"(</actuators>
<sensors><handbot_rope_launcher/>)" + extra_sensors + R"(</sensors>
<params )" + params + R"(/></handbot_climb_controller>
)" + WheelsController("wc", 0, 0) + R"(
<test_wheels_controller id="lit" library="libtest_controllers"><actuators><differential_steering/><leds/></actuators>
<params color="red"/></test_wheels_controller>
</controllers>)";
  e.arena_attributes = "size=\"" + arena_size + "\" center=\"0,0," + std::to_string(0.5 * std::stod(arena_size.substr(arena_size.rfind(',') + 1))) + "\"";
  e.arena = "<hand-bot id=\"hb0\"><body position=\"0,0,0\"/><controller config=\"hc\"/></hand-bot>" + extra_arena;
  e.engines = "<physics_engines><ode id=\"ode\"/></physics_engines>";
  e.extra = "<media><led id=\"leds\"/></media>";
  return e.Text();
}

template <typename T>
T& Device(sim::Entity& robot) {
  for (auto& s : robot.controllable->sensors)
    if (auto* t = dynamic_cast<T*>(&s->Interface())) return *t;
  for (auto& a : robot.controllable->actuators)
    if (auto* t = dynamic_cast<T*>(&a->Interface())) return *t;
  FAIL("the robot has no such device");
  throw;
}

}  // namespace

TEST_CASE("a hand-bot launches its rope then attaches and climbs to a given height") {
  NoWarnings no_warnings;
  auto s = Load(Climbing("climb_height=\"0.6\" climb_speed=\"0.1\""));
  sim::Entity& hb = FindMutable(*s, "hb0");
  auto& rope = Device<CCI_HandBotRopeLauncherSensor>(hb);
  const math::Vector3 start = hb.body.position;
  bool attached_at_floor = false;
  for (int i = 0; i < 200; ++i) {
    s->Step();
    // The magnet catches while the hand-bot still stands on the floor: the launch takes
    // (2 m - 0.3 m) / 2 m/s, under a second.
    if (rope.GetReading().state == CCI_HandBotRopeLauncherSensor::State::kAttached && !attached_at_floor) {
      attached_at_floor = true;
      CHECK(s->Tick() <= 12);
      CHECK(hb.body.position.z() < 0.01);
    }
  }
  CHECK(attached_at_floor);
  // At 0.6 m (the controller stops within 5 mm), straight up, level, and holding.
  CHECK(hb.body.position.z() - start.z() == Approx(0.6).margin(0.01));
  CHECK((hb.body.position.head<2>() - start.head<2>()).norm() < 1e-6);
  CHECK((hb.body.orientation * math::Vector3::UnitZ()).z() > 0.9999);
  CHECK(rope.GetReading().climbed_m == Approx(0.6).margin(0.01));
  CHECK(rope.GetReading().rope_length_m == Approx(2.0 - 0.3 - 0.6).margin(0.01));
  const double z = hb.body.position.z();
  for (int i = 0; i < 50; ++i) s->Step();
  CHECK(hb.body.position.z() == Approx(z).margin(0.002));
  // Its ring is green while it holds.
  CHECK(hb.leds->leds[0].color == Color::Green());
  no_warnings.Check();
}

TEST_CASE("a hand-bot that lets go of the ceiling falls back to the floor and rewinds") {
  auto s = Load(Climbing("climb_height=\"0.4\" climb_speed=\"0.1\" release_after=\"10\""));
  sim::Entity& hb = FindMutable(*s, "hb0");
  auto& rope = Device<CCI_HandBotRopeLauncherSensor>(hb);
  double highest = 0;
  for (int i = 0; i < 150; ++i) {
    s->Step();
    highest = std::max(highest, hb.body.position.z());
  }
  CHECK(highest == Approx(0.4).margin(0.01));
  CHECK(hb.body.position.z() < 0.005);
  CHECK(rope.GetReading().state == CCI_HandBotRopeLauncherSensor::State::kRewound);
}

TEST_CASE("a ceiling out of the rope's reach: the magnet falls back") {
  auto s = Load(Climbing("climb_height=\"0.5\"", "4,4,6"));  // 5.7 m above the launcher, 4 m of rope
  sim::Entity& hb = FindMutable(*s, "hb0");
  auto& rope = Device<CCI_HandBotRopeLauncherSensor>(hb);
  bool launched = false;
  for (int i = 0; i < 25; ++i) {
    s->Step();
    launched = launched || rope.GetReading().state == CCI_HandBotRopeLauncherSensor::State::kLaunching;
    CHECK(rope.GetReading().state != CCI_HandBotRopeLauncherSensor::State::kAttached);
  }
  CHECK(launched);
  CHECK(hb.body.position.z() < 0.005);
}

TEST_CASE("hand-bot arms and grippers move to their commands at their speeds") {
  auto s = Load(Climbing("start_tick=\"100000\"", "4,4,2", "", "<handbot_arms/>", "<handbot_arms/><handbot_grippers/>"));
  sim::Entity& hb = FindMutable(*s, "hb0");
  auto& arms = Device<CCI_HandBotArmsActuator>(hb);
  auto& grippers = Device<CCI_HandBotGrippersActuator>(hb);
  auto& encoders = Device<CCI_HandBotArmsSensor>(hb);
  arms.SetHeadRotation(math::Radians(0.5));
  arms.SetArmsAperture(math::Radians(0.3), math::Radians(2.0));  // 2 rad: beyond pi/2
  arms.SetArmsExtension(0.1, 0.5);                               // 0.5 m: beyond the limit
  grippers.SetGripper(CCI_HandBotGrippersActuator::Side::kLeft, {math::Radians(1.0), math::Radians(0.0)});
  s->Step();
  s->Step();  // the encoders read what the last act phase did
  // One tick: 0.1 rad of head, 0.1 rad of aperture, 5 mm of extension.
  CHECK(encoders.GetReading().head_rotation.Value() == Approx(0.1));
  CHECK(encoders.GetReading().left_extension_m == Approx(0.005));
  for (int i = 0; i < 40; ++i) s->Step();
  const auto& r = encoders.GetReading();
  CHECK(r.head_rotation.Value() == Approx(0.5));
  CHECK(r.left_aperture.Value() == Approx(0.3));
  CHECK(r.right_aperture.Value() == Approx(math::kPi / 2));
  CHECK(r.left_extension_m == Approx(0.1));
  CHECK(r.right_extension_m == Approx(CCI_HandBotArmsActuator::kMaxExtension));
}

TEST_CASE("the proximity sensors of a gripper see what is beside it") {
  // Arms folded (aperture 0), head straight: the left gripper is at (0.16, 0.04, 0.24). A box
  // 0.05 m to its left (its rim at y = 0.06, the box's face at y = 0.11).
  const std::string box = R"(<box id="box" size="0.1,0.1,0.5"><body position="0.16,0.16,0"/></box>)";
  auto s = Load(Climbing("start_tick=\"100000\"", "4,4,2", box, "<handbot_gripper_proximity range=\"0.1\"/>"));
  sim::Entity& hb = FindMutable(*s, "hb0");
  auto& proximity = Device<CCI_HandBotGripperProximitySensor>(hb);
  s->Step();
  const auto& left = proximity.GetLeftReadings();
  const auto& right = proximity.GetRightReadings();
  CHECK(left[0].value == Approx(0.5).margin(1e-9));  // sensor 0 faces the arm's left
  CHECK(left[3].value == 0.0);                       // up: nothing above
  CHECK(left[6].value == 0.0);                       // right: the other gripper's side is clear
  for (const auto& reading : right) CHECK(reading.value == 0.0);
}

TEST_CASE("the head camera sees lit LEDs in front of the head and not behind") {
  const std::string robots = R"(<foot-bot id="front"><body position="1.5,0,0"/><controller config="lit"/></foot-bot>
<foot-bot id="behind"><body position="-1.5,0,0"/><controller config="lit"/></foot-bot>)";
  auto s = Load(Climbing("start_tick=\"100000\"", "4,4,2", robots, "<handbot_head_camera enabled=\"true\"/>",
                         "<handbot_arms/>"));
  sim::Entity& hb = FindMutable(*s, "hb0");
  auto& camera = Device<CCI_HandBotHeadCameraSensor>(hb);
  s->Step();
  s->Step();
  REQUIRE(!camera.GetBlobs().empty());
  for (const ColoredBlob& b : camera.GetBlobs()) {
    CHECK(b.color == Color::Red());
    CHECK(std::abs(b.angle.Value()) < 0.1);
    CHECK(b.distance_m == Approx(1.5).margin(0.09));
  }
  // Turn the head round: now only the one behind the body is in view.
  Device<CCI_HandBotArmsActuator>(hb).SetHeadRotation(math::Radians(math::kPi));
  for (int i = 0; i < 40; ++i) s->Step();
  REQUIRE(!camera.GetBlobs().empty());
  for (const ColoredBlob& b : camera.GetBlobs()) CHECK(std::abs(b.angle.Value()) < 0.1);  // from the head's front
  CHECK(camera.GetBlobs().size() <= 12);
}
