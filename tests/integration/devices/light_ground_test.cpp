// Light and ground sensors against hand-computed cases: a light straight ahead, a light behind
// a box, a ground sensor over a black square, a grey floor under the contact threshold.
#include <cmath>

#include "common/robots/eyebot/ci_eyebot_light_sensor.h"
#include "common/robots/footbot/ci_footbot_base_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "integration/devices/devices_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

TEST_CASE("light sensors: a light straight ahead reads intensity cos / (1 + (d / half)^2)") {
  NoWarnings no_warnings;
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, "", "<footbot_light/>") +
                  WheelsConfig("near", 0, 0, "", R"(<footbot_light range="0.5"/>)") + "</controllers>";
  // The light at the height of the ring (0.12 m), 1 m ahead of fb0: 1 / (1 + 1) = 0.5 times
  // the cosine between each sensor and the light. fb1 (range 0.5 m) is 2 m from the light.
  e.arena = FootBot("fb0", "0,0,0", 0, "c") + FootBot("fb1", "-1,0.5,0", 0, "near") +
            R"(<light id="sun" intensity="1"><body position="1,0,0.12"/></light>)";
  auto s = Load(e.Text());
  s->Step();
  const auto& r = SensorOf<CCI_FootBotLightSensor>(*s, "fb0").GetReadings();
  const double deg = math::kPi / 180;
  CHECK(r[0].value == Approx(0.5 * std::cos(7.5 * deg)).margin(1e-12));
  CHECK(r[23].value == Approx(0.5 * std::cos(7.5 * deg)).margin(1e-12));
  CHECK(r[1].value == Approx(0.5 * std::cos(22.5 * deg)).margin(1e-12));
  CHECK(r[5].value == Approx(0.5 * std::cos(82.5 * deg)).margin(1e-12));
  CHECK(r[18].value == Approx(0.5 * std::cos(82.5 * deg)).margin(1e-12));
  for (std::size_t i = 6; i <= 17; ++i) CHECK(r[i].value == 0.0);  // facing away
  for (const auto& reading : SensorOf<CCI_FootBotLightSensor>(*s, "fb1").GetReadings()) CHECK(reading.value == 0.0);
  no_warnings.Check();
}

TEST_CASE("light sensors: a light behind a box is occluded, two lights add up") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, "", "<footbot_light/>") + "</controllers>";
  e.arena = FootBot("fb0", "0,0,0", 0, "c") +
            R"(<light id="behind_box" intensity="1"><body position="1,0,0.12"/></light>)"
            R"(<box id="box" size="0.1,0.4,0.5"><body position="0.5,0,0"/></box>)"
            R"(<light id="left" intensity="2"><body position="0,1,0.12"/></light>)";
  auto s = Load(e.Text());
  s->Step();
  const auto& r = SensorOf<CCI_FootBotLightSensor>(*s, "fb0").GetReadings();
  // Only the light on the left (+y, 90 deg) counts: 2 / (1 + 1) = 1 times the cosine.
  CHECK(r[0].value == Approx(std::cos(82.5 * math::kPi / 180)).margin(1e-12));
  CHECK(r[23].value == 0.0);
  CHECK(r[5].value == Approx(std::cos(7.5 * math::kPi / 180)).margin(1e-12));
  CHECK(r[6].value == Approx(std::cos(7.5 * math::kPi / 180)).margin(1e-12));
  CHECK(r[18].value == 0.0);
}

TEST_CASE("light sensors: the eye-bot's ring, 0.10 m above its base, sees over a wall the foot-bot does not") {
  NoWarnings no_warnings;
  Experiment e;
  e.arena_attributes = R"(size="4,4,3" center="0,0,1.5")";
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, "", R"(<footbot_light range="2"/>)") +
                  R"(<test_chatty_controller id="idle" library="libtest_controllers"><sensors><eyebot_light range="1.5"/></sensors></test_chatty_controller>)" +
                  "</controllers>";
  // A light 1 m ahead of eb0 (on the ground) at its ring's height, and one 1 m ahead of eb1 (at
  // 1 m) and of fb0 below it, at eb1's ring's height, behind a 1 m wall. The rings' ranges keep
  // each robot to the light 1 m (1.4 m for fb0) from it.
  e.arena = R"(<eye-bot id="eb0"><body position="-1,-1,0"/><controller config="idle"/></eye-bot>
    <light id="low" intensity="1"><body position="0,-1,0.10"/></light>
    <eye-bot id="eb1"><body position="-1,1,1"/><controller config="idle"/></eye-bot>)" +
            FootBot("fb0", "-1,1,0", 0, "c") +
            R"(<box id="wall" size="0.1,0.6,1"><body position="-0.5,1,0"/></box>
    <light id="high" intensity="1"><body position="0,1,1.10"/></light>)";
  e.engines = R"(<physics_engines><kinematics2d id="k2d"><entities type="foot-bot"/></kinematics2d>
    <pointmass3d id="pm3d"><entities type="eye-bot"/></pointmass3d></physics_engines>)";
  auto s = Load(e.Text());
  s->Step();
  const auto& low = SensorOf<CCI_EyeBotLightSensor>(*s, "eb0").GetReadings();
  const double deg = math::kPi / 180;
  CHECK(low[0].value == Approx(0.5 * std::cos(7.5 * deg)).margin(1e-12));
  CHECK(low[23].value == Approx(0.5 * std::cos(7.5 * deg)).margin(1e-12));
  CHECK(low[5].value == Approx(0.5 * std::cos(82.5 * deg)).margin(1e-9));
  for (std::size_t i = 6; i <= 17; ++i) CHECK(low[i].value == 0.0);
  // eb1 flies above the wall: the high light is 1 m ahead, level with its ring.
  const auto& high = SensorOf<CCI_EyeBotLightSensor>(*s, "eb1").GetReadings();
  CHECK(high[0].value == Approx(0.5 * std::cos(7.5 * deg)).margin(1e-12));
  CHECK(high[5].value == Approx(0.5 * std::cos(82.5 * deg)).margin(1e-9));
  // The foot-bot under it: the wall hides the high light.
  for (const auto& reading : SensorOf<CCI_FootBotLightSensor>(*s, "fb0").GetReadings()) CHECK(reading.value == 0.0);
  no_warnings.Check();
}

namespace {

// A white floor with a black 0.2 m square at (0.5, 0), another at (-0.5, 0) and a grey disc.
const char* kFloor = R"(<floor id="floor" source="pattern" color="white">
  <rectangle center="0.5,0" size="0.2,0.2" color="black"/>
  <rectangle center="-0.5,0" size="0.2,0.2" color="black"/>
  <circle center="1.2,1.2" radius="0.2" color="gray"/>
</floor>)";

}  // namespace

TEST_CASE("ground sensors: over a black square they read black, at its edge only the sensors over it") {
  NoWarnings no_warnings;
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, "", "<footbot_motor_ground/><footbot_base_ground/>") +
                  "</controllers>";
  // fb0 centred on the square; fb1 0.13 m behind the other one's centre, facing it: its front
  // sensors (x = -0.63 + 0.063 cos 22.5 deg = -0.572, base: -0.63 + 0.075 cos 45 deg = -0.577)
  // are over it, the others (x <= -0.63 + 0.063 cos 67.5 deg = -0.606) are not; fb2 on grey.
  e.arena = std::string(kFloor) + FootBot("fb0", "0.5,0,0", 30, "c") + FootBot("fb1", "-0.63,0,0", 0, "c") +
            FootBot("fb2", "1.2,1.2,0", 0, "c");
  auto s = Load(e.Text());
  s->Step();
  for (const auto& r : SensorOf<CCI_FootBotMotorGroundSensor>(*s, "fb0").GetReadings()) CHECK(r.value == 0.0);
  for (const auto& r : SensorOf<CCI_FootBotBaseGroundSensor>(*s, "fb0").GetReadings()) CHECK(r.value == 0.0);

  const auto& motor = SensorOf<CCI_FootBotMotorGroundSensor>(*s, "fb1").GetReadings();
  const double expected_motor[8] = {0, 1, 1, 1, 1, 1, 1, 0};
  for (std::size_t i = 0; i < 8; ++i) CHECK(motor[i].value == expected_motor[i]);
  CHECK(motor[0].offset_m.x() == Approx(0.063 * std::cos(math::kPi / 8)).margin(1e-15));
  const auto& base = SensorOf<CCI_FootBotBaseGroundSensor>(*s, "fb1").GetReadings();
  const double expected_base[4] = {0, 1, 1, 0};  // front-left, back-left, back-right, front-right
  for (std::size_t i = 0; i < 4; ++i) CHECK(base[i].value == expected_base[i]);

  // Grey (127, 127, 127) is 127/255 = 0.498: below the contact sensors' threshold of 0.5.
  for (const auto& r : SensorOf<CCI_FootBotMotorGroundSensor>(*s, "fb2").GetReadings())
    CHECK(r.value == Approx(127.0 / 255.0).margin(1e-15));
  for (const auto& r : SensorOf<CCI_FootBotBaseGroundSensor>(*s, "fb2").GetReadings()) CHECK(r.value == 0.0);
  no_warnings.Check();
}

TEST_CASE("the floor: a checkerboard pattern, and loop functions may replace the colour function") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, "", "<footbot_motor_ground/>") + "</controllers>";
  e.arena = R"(<floor id="floor" source="pattern" color="white" checkerboard="0.5" color2="blue"/>)" +
            FootBot("fb0", "1,1,0", 0, "c");
  auto s = Load(e.Text());
  sim::FloorPart* floor = s->GetSpace().Floor();
  REQUIRE(floor != nullptr);
  CHECK(floor->ColorAt({0.25, 0.25}) == Color::White());
  CHECK(floor->ColorAt({0.75, 0.25}) == Color::Blue());
  CHECK(floor->ColorAt({-0.25, 0.25}) == Color::Blue());
  CHECK(floor->ColorAt({-0.25, -0.25}) == Color::White());
  floor->SetColorFunction([](const math::Vector2& p) { return p.x() > 1.0 ? Color::Black() : Color::White(); });
  s->Step();
  const auto& r = SensorOf<CCI_FootBotMotorGroundSensor>(*s, "fb0").GetReadings();
  CHECK(r[0].value == 0.0);  // front: x > 1
  CHECK(r[3].value == 1.0);  // back: x < 1
}
