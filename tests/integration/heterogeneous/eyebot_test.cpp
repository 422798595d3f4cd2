// The eye-bot in pointmass3d: take-off, waypoint, ceiling, its light seen from below; flying
// over foot-bots; its sensors.
#include <catch2/catch_approx.hpp>

#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/robots/eyebot/ci_eyebot_attitude_sensor.h"
#include "common/robots/eyebot/ci_eyebot_distance_scanner_sensor.h"
#include "common/robots/eyebot/ci_eyebot_pan_tilt_camera.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "integration/heterogeneous/heterogeneous_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using Catch::Approx;

namespace {

template <typename T>
T& Device(sim::Entity& robot) {
  for (auto& s : robot.controllable->sensors)
    if (auto* t = dynamic_cast<T*>(&s->Interface())) return *t;
  for (auto& a : robot.controllable->actuators)
    if (auto* t = dynamic_cast<T*>(&a->Interface())) return *t;
  FAIL("the robot has no such device");
  throw;
}

// An eye-bot running the waypoint controller with `params`, foot-bots in kinematics2d.
std::string Flying(const std::string& params, const std::string& arena, const std::string& footbot_controller,
                   const std::string& eyebot_sensors = "", const std::string& eyebot_actuators = "") {
  Experiment e;
  e.controllers = R"(<controllers>
<eyebot_mark_waypoint_controller id="ec" library="libheterogeneous_controllers">
<actuators><eyebot_flight/><eyebot_ceiling_attachment/><eyebot_rgb_light/>)" + eyebot_actuators + R"(</actuators>
<sensors><positioning/><eyebot_ceiling_attachment/>)" + eyebot_sensors + R"(</sensors>
<params )" + params + R"(/></eyebot_mark_waypoint_controller>
)" + footbot_controller + "</controllers>";
  e.arena_attributes = R"(size="4,4,2" center="0,0,1")";
  e.arena = arena;
  e.engines = R"(<physics_engines><kinematics2d id="k2d"><entities type="foot-bot"/></kinematics2d>
<pointmass3d id="flight"><entities type="eye-bot"/></pointmass3d></physics_engines>)";
  e.extra = "<media><led id=\"leds\"/></media>";
  return e.Text();
}

}  // namespace

TEST_CASE("an eye-bot takes off and reaches its waypoint and hangs from the ceiling and a foot-bot below sees its light") {
  NoWarnings no_warnings;
  const math::Vector3 waypoint(1.0, 0.5, 1.2);
  const std::string arena = R"(<eye-bot id="eb0"><body position="-1,-1,0"/><controller config="ec"/></eye-bot>
<foot-bot id="fb0"><body position="1.0,0.5,0"/><controller config="wc"/></foot-bot>)";
  auto s = Load(Flying("waypoints=\"1.0,0.5,1.2\" light_colors=\"green\"", arena,
                       WheelsController("wc", 0, 0, "<colored_blob_perspective_camera enabled=\"true\"/>")));
  sim::Entity& eb = FindMutable(*s, "eb0");
  sim::Entity& fb = FindMutable(*s, "fb0");
  const auto& flight = *eb.FindPart<sim::FlightPart>();
  auto& camera = Device<CCI_ColoredBlobPerspectiveCameraSensor>(fb);
  bool took_off = false, at_waypoint = false, attached = false;
  double closest = 1e9;
  for (int i = 0; i < 300 && !attached; ++i) {
    s->Step();
    took_off = took_off || eb.body.position.z() > 0.1;
    if (!at_waypoint) closest = std::min(closest, (eb.body.position - waypoint).norm());
    for (const auto& change : s->StateChanges()) {
      if (change.change.label == "at_waypoint") {
        at_waypoint = true;
        INFO("at tick " << s->Tick() << " the eye-bot is at " << eb.body.position.transpose());
        CHECK((eb.body.position - waypoint).norm() < 0.05);
      }
    }
    attached = flight.attached_to_ceiling;
    // It flies over the foot-bot without touching it.
    CHECK(FirstOverlap(*s, 0.0).empty());
  }
  CHECK(took_off);
  CHECK(at_waypoint);
  CHECK(closest < 0.05);
  REQUIRE(attached);
  // Hanging from the ceiling right above the waypoint.
  CHECK(eb.body.position.z() + eb.body.shape.Height() == Approx(2.0));
  CHECK((eb.body.position.head<2>() - waypoint.head<2>()).norm() < 0.05);
  // The light goes on once attached; the foot-bot's ceiling camera sees it straight above.
  for (int i = 0; i < 3; ++i) s->Step();
  CHECK(eb.leds->leds[0].color == Color::Green());
  REQUIRE(camera.GetBlobs().size() == 1);
  CHECK(camera.GetBlobs()[0].color == Color::Green());
  CHECK(camera.GetBlobs()[0].distance_m < 0.05);
  // It stays there.
  const math::Vector3 hanging = eb.body.position;
  for (int i = 0; i < 20; ++i) s->Step();
  CHECK(eb.body.position == hanging);
  no_warnings.Check();
}

TEST_CASE("a foot-bot drives under a hovering eye-bot and does not sense it") {
  NoWarnings no_warnings;
  // The eye-bot hovers where it starts, 0.5 m up; the foot-bot passes under it.
  const std::string arena = R"(<eye-bot id="eb0"><body position="0,0,0.5"/><controller config="ec"/></eye-bot>
<foot-bot id="fb0"><body position="-0.6,0,0"/><controller config="wc"/></foot-bot>)";
  auto s = Load(Flying("waypoints=\"0,0,0.5\" attach=\"false\"", arena,
                       WheelsController("wc", 10, 10, "<footbot_proximity/>")));
  sim::Entity& eb = FindMutable(*s, "eb0");
  sim::Entity& fb = FindMutable(*s, "fb0");
  auto& proximity = Device<CCI_FootBotProximitySensor>(fb);
  for (int i = 0; i < 120; ++i) {
    s->Step();
    for (const auto& r : proximity.GetReadings()) CHECK(r.value == 0.0);
  }
  CHECK(fb.body.position.x() == Approx(0.6).margin(1e-9));  // 12 s at 10 cm/s, never blocked
  CHECK((eb.body.position - math::Vector3(0, 0, 0.5)).norm() < 1e-9);
  no_warnings.Check();
}

TEST_CASE("eye-bot sensors: attitude and distance scanner and pan-tilt camera") {
  const std::string arena = R"(<eye-bot id="eb0"><body position="0,0,0"/><controller config="ec"/></eye-bot>
<box id="wall" size="0.1,4,2"><body position="1.55,0,0"/></box>
<foot-bot id="fb0"><body position="-1,0,0"/><controller config="lit"/></foot-bot>)";
  const std::string lit = R"(<test_wheels_controller id="lit" library="libtest_controllers"><actuators><differential_steering/><leds/></actuators>
<params color="blue"/></test_wheels_controller>)";
  auto s = Load(Flying("waypoints=\"0,0,1\" attach=\"false\"", arena, lit,
                       "<eyebot_attitude/><eyebot_altitude/><eyebot_distance_scanner resolution=\"5\"/>"
                       "<eyebot_pan_tilt_camera enabled=\"true\" field_of_view=\"60\"/>",
                       "<eyebot_distance_scanner enabled=\"true\" rpm=\"60\"/><eyebot_pan_tilt_camera/>"));
  sim::Entity& eb = FindMutable(*s, "eb0");
  auto& attitude = Device<CCI_EyeBotAttitudeSensor>(eb);
  auto& altitude = Device<CCI_EyeBotAltitudeSensor>(eb);
  auto& scanner = Device<CCI_EyeBotDistanceScannerSensor>(eb);
  auto& camera = Device<CCI_EyeBotPanTiltCameraSensor>(eb);
  auto& pan_tilt = Device<CCI_EyeBotPanTiltCameraActuator>(eb);
  // Straight up: no tilt.
  for (int i = 0; i < 3; ++i) s->Step();
  CHECK(attitude.GetReading().pitch.Value() == Approx(0.0).margin(1e-12));
  CHECK(altitude.GetAltitude() > 0.0);
  for (int i = 0; i < 100; ++i) s->Step();
  CHECK(altitude.GetAltitude() == Approx(1.0).margin(0.01));
  // The wall's face is at x = 1.5: the sensor facing it (angle 0) reads 1.5 m from the axis.
  bool saw_wall = false;
  for (int i = 0; i < 10; ++i) {
    s->Step();
    for (const auto& r : scanner.GetReadings()) {
      if (std::abs(r.angle.Value()) < 0.05) {
        saw_wall = true;
        CHECK(r.distance_m == Approx(1.5 / std::cos(r.angle.Value())).margin(1e-6));
      }
      if (std::abs(std::abs(r.angle.Value()) - math::kPi) < 0.05)
        CHECK(r.distance_m == CCI_EyeBotDistanceScannerSensor::kNoObstacle);  // nothing within 1.5 m behind
    }
  }
  CHECK(saw_wall);
  // Looking straight down, the camera does not see the foot-bot 1 m away; tilted towards it, it does.
  CHECK(camera.GetBlobs().empty());
  pan_tilt.SetPan(math::Radians(math::kPi));
  pan_tilt.SetTilt(math::Radians(math::kPi / 4));
  for (int i = 0; i < 15; ++i) s->Step();
  CHECK(camera.GetPan().Value() == Approx(math::kPi));
  REQUIRE(!camera.GetBlobs().empty());
  for (const ColoredBlob& b : camera.GetBlobs()) {
    CHECK(b.color == Color::Blue());
    CHECK(std::abs(math::AngleDifference(b.angle, math::Radians(math::kPi)).Value()) < 0.1);
    CHECK(b.distance_m == Approx(1.0).margin(0.09));
  }
}

TEST_CASE("an eye-bot in the way of another stops: pointmass3d keeps them apart") {
  // Two eye-bots flying head-on at the same height.
  const std::string arena = R"(<eye-bot id="eb0"><body position="-1,0,0.5"/><controller config="ec"/></eye-bot>
<eye-bot id="eb1"><body position="1,0,0.5"/><controller config="ec"/></eye-bot>
<foot-bot id="fb0"><body position="0,-1.5,0"/><controller config="wc"/></foot-bot>)";
  auto s = Load(Flying("waypoints=\"1.5,0,0.5;-1.5,0,0.5\" attach=\"false\"", arena, WheelsController("wc", 0, 0)));
  for (int i = 0; i < 100; ++i) {
    s->Step();
    INFO("tick " << s->Tick());
    REQUIRE(FirstOverlap(*s, 0.0).empty());
  }
}
