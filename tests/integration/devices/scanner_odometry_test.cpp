// The distance scanner, the wheel encoders, the battery, the positioning sensor and the beacon.
#include <cmath>

#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/robots/footbot/ci_footbot_beacon_actuator.h"
#include "common/robots/footbot/ci_footbot_distance_scanner_actuator.h"
#include "common/robots/footbot/ci_footbot_distance_scanner_sensor.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "integration/devices/devices_harness.h"
#include "simulator/media/led_medium.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

std::unique_ptr<sim::Simulation> ScannerExperiment(const std::string& sensor_attributes = "") {
  Experiment e;
  e.controllers = "<controllers>" +
                  WheelsConfig("c", 0, 0, "<footbot_distance_scanner/>", "<footbot_distance_scanner " + sensor_attributes + "/>") +
                  "</controllers>";
  // A post 0.15 m ahead of fb0's axis (0.2 - 0.05), a wall 0.5 m to its left.
  e.arena = FootBot("fb0", "0,0,0", 0, "c") +
            R"(<cylinder id="post" radius="0.05" height="0.3"><body position="0.2,0,0"/></cylinder>)"
            R"(<box id="wall" size="1,0.1,0.5"><body position="0,0.55,0"/></box>)";
  return Load(e.Text());
}

}  // namespace

TEST_CASE("distance scanner: off, then held at an angle: short and long readings of each side") {
  NoWarnings no_warnings;
  auto s = ScannerExperiment();
  auto& scanner = SensorOf<CCI_FootBotDistanceScannerSensor>(*s, "fb0");
  s->Step();
  CHECK(scanner.GetShortRangeReadings().empty());  // off: no readings
  CHECK(scanner.GetLongRangeReadings().empty());
  ActuatorOf<CCI_FootBotDistanceScannerActuator>(*s, "fb0").SetAngle(math::Radians(0));
  s->Step();  // the platform turns in this act phase
  s->Step();  // and is read in this sense phase
  const auto& near = scanner.GetShortRangeReadings();
  const auto& far = scanner.GetLongRangeReadings();
  REQUIRE(near.size() == 2);
  REQUIRE(far.size() == 2);
  CHECK(near[0].angle.Value() == Approx(0.0).margin(1e-12));
  CHECK(near[0].distance_m == Approx(0.15).margin(1e-12));   // the post
  CHECK(std::abs(near[1].angle.Value()) == Approx(math::kPi).margin(1e-12));
  CHECK(near[1].distance_m == CCI_FootBotDistanceScannerSensor::kNoObstacle);
  CHECK(far[0].angle.Value() == Approx(math::kPi / 2).margin(1e-12));
  CHECK(far[0].distance_m == Approx(0.5).margin(1e-12));     // the wall
  CHECK(far[1].angle.Value() == Approx(-math::kPi / 2).margin(1e-12));
  CHECK(far[1].distance_m == CCI_FootBotDistanceScannerSensor::kNoObstacle);
  no_warnings.Check();
}

TEST_CASE("distance scanner: rotating, samples spread over the tick's sweep") {
  auto s = ScannerExperiment(R"(samples_per_tick="2")");
  ActuatorOf<CCI_FootBotDistanceScannerActuator>(*s, "fb0").SetRPM(60);  // 2 pi rad/s: 0.2 pi per tick
  s->Step();
  s->Step();
  const auto& near = SensorOf<CCI_FootBotDistanceScannerSensor>(*s, "fb0").GetShortRangeReadings();
  REQUIRE(near.size() == 4);  // two samples, two short-range sensors
  // The sweep of tick 1: from 0 to 0.2 pi; samples at 0.1 pi and 0.2 pi.
  CHECK(near[0].angle.Value() == Approx(0.1 * math::kPi).margin(1e-12));
  CHECK(near[2].angle.Value() == Approx(0.2 * math::kPi).margin(1e-12));
  CHECK(near[1].angle.Value() == Approx(-0.9 * math::kPi).margin(1e-12));
}

TEST_CASE("wheel encoders, battery and positioning follow the motion") {
  NoWarnings no_warnings;
  Experiment e;
  e.controllers = "<controllers>" +
                  WheelsConfig("c", 5, 5, "", "<differential_steering/><battery/><positioning/>") +
                  WheelsConfig("t", 5, 7, "", "<differential_steering/>") + "</controllers>";
  e.arena = FootBot("fb0", "0,0,0", 0, "c") + FootBot("fb1", "1,1,0", 0, "t");
  auto s = Load(e.Text());
  for (int i = 0; i < 11; ++i) s->Step();
  const auto& wheels = SensorOf<CCI_DifferentialSteeringSensor>(*s, "fb1").GetReading();
  CHECK(wheels.velocity_left_cm_s == 5.0);
  CHECK(wheels.velocity_right_cm_s == 7.0);
  CHECK(wheels.distance_left_cm == Approx(0.5).margin(1e-12));
  CHECK(wheels.distance_right_cm == Approx(0.7).margin(1e-12));
  CHECK(wheels.axle_length_cm == Approx(14.0).margin(1e-12));
  // Drain per tick: 1e-5 /s * 0.1 s idle + 1e-3 /m * 0.005 m; tick 1 saw no motion yet.
  const auto& battery = SensorOf<CCI_BatterySensor>(*s, "fb0").GetReading();
  CHECK(battery.available_charge == Approx(1.0 - 1e-6 - 10 * 6e-6).margin(1e-12));
  CHECK(battery.time_left_s == Approx((1.0 - 1e-6 - 10 * 6e-6) / 6e-5).epsilon(1e-9));
  // Read at the start of tick 11: after 10 ticks of 0.005 m.
  const auto& where = SensorOf<CCI_PositioningSensor>(*s, "fb0").GetReading();
  CHECK(where.position_m.x() == Approx(0.05).margin(1e-12));
  CHECK(where.position_m.y() == 0.0);
  CHECK(math::Yaw(where.orientation).Value() == Approx(0.0).margin(1e-12));
  no_warnings.Check();
}

TEST_CASE("the beacon is an LED of the medium, on top of the robot") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, "<footbot_beacon/>", "") + "</controllers>";
  e.arena = FootBot("fb0", "0.5,0.5,0", 0, "c");
  e.extra = R"(<media><led id="leds"/></media>)";
  auto s = Load(e.Text());
  ActuatorOf<CCI_FootBotBeaconActuator>(*s, "fb0").SetColor(Color::Magenta());
  s->Step();
  REQUIRE(s->Media().size() == 1);
  const auto* medium = dynamic_cast<const sim::LEDMedium*>(s->Media()[0].get());
  REQUIRE(medium != nullptr);
  REQUIRE(medium->LEDs().size() == 1);  // the ring is off
  CHECK(medium->LEDs()[0].color == Color::Magenta());
  CHECK(medium->LEDs()[0].position_m.isApprox(math::Vector3(0.5, 0.5, 0.3)));
  CHECK(medium->MaxHeight() == Approx(0.3));
}
