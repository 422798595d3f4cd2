// The boards' CAN layouts (common/robots/footbot/footbot_can_frames.h), frame by frame: this machine has no CAN
// interface (not even vcan), so the bus is played by hand here.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>

#include "common/robots/footbot/footbot_can_frames.h"
#include "common/hil/wire.h"

using namespace swarmanoid;
using namespace swarmanoid::hil;
using Catch::Matchers::ContainsSubstring;

TEST_CASE("can: fixed point saturates and rounds, NaN is zero", "[can]") {
  CHECK(can::ToFraction(0.0) == 0);
  CHECK(can::ToFraction(1.0) == 65535);
  CHECK(can::ToFraction(2.0) == 65535);
  CHECK(can::ToFraction(-1.0) == 0);
  CHECK(can::ToFraction(std::nan("")) == 0);
  CHECK(can::ToFraction(0.5) == 32768);
  CHECK(can::ToFixed(12.345, 0.01) == 1235);
  CHECK(can::ToFixed(-400.0, 0.01) == -32768);
  CHECK(can::ToFixed(400.0, 0.01) == 32767);
  CHECK(can::FromFixed(-1000, 0.01) == -10.0);
}

TEST_CASE("can: SYNC and the commands have the documented ids, lengths and bytes", "[can]") {
  const can::Frame sync = can::EncodeSync(0x01020304);
  CHECK(sync.id == 0x080);
  CHECK(sync.dlc == 4);
  CHECK(sync.data[0] == 0x04);
  CHECK(sync.data[3] == 0x01);

  CCI_DifferentialSteeringActuator wheels;
  wheels.SetLinearVelocity(-10.0, 12.34);
  const can::Frame w = can::EncodeWheels(wheels);
  CHECK(w.id == 0x100);
  CHECK(w.dlc == 4);
  CHECK(static_cast<std::int16_t>(w.data[0] | w.data[1] << 8) == -1000);
  CHECK(static_cast<std::int16_t>(w.data[2] | w.data[3] << 8) == 1234);
  // The motor micro-controller's side reads the same speeds back (to 0.01 cm/s).
  CCI_DifferentialSteeringActuator motor;
  CHECK(can::Decode(w, motor));
  CHECK(motor.LeftVelocity() == -10.0);
  CHECK(std::abs(motor.RightVelocity() - 12.34) < 0.005);

  CCI_LEDsActuator leds;
  leds.Resize(12);
  leds.SetSingleColor(0, Color::Red());
  leds.SetSingleColor(11, Color::Blue());
  std::vector<can::Frame> frames;
  can::EncodeLEDs(leds, frames);
  REQUIRE(frames.size() == 6);
  CHECK(frames[0].id == 0x110);
  CHECK(frames[0].dlc == 7);
  CHECK(frames[0].data[0] == 0);
  CHECK(frames[0].data[1] == 255);
  CHECK(frames[5].data[0] == 10);
  CHECK(frames[5].data[6] == 255);
  CCI_LEDsActuator ring;
  ring.Resize(12);
  for (const auto& f : frames) CHECK(can::Decode(f, ring));
  CHECK(ring.Colors() == leds.Colors());

  CCI_FootBotBeaconActuator beacon;
  beacon.SetColor(Color::Yellow());
  const can::Frame b = can::EncodeBeacon(beacon);
  CHECK(b.id == 0x120);
  CHECK(b.dlc == 3);
  CCI_FootBotBeaconActuator top;
  CHECK(can::Decode(b, top));
  CHECK(top.GetColor() == Color::Yellow());
  // A frame is taken only by its own device.
  CHECK_FALSE(can::Decode(b, ring));
  CHECK_FALSE(can::Decode(w, top));
}

TEST_CASE("can: sensor reports fill the robot's devices to 16-bit precision", "[can]") {
  std::array<double, 24> values{};
  for (std::size_t i = 0; i < 24; ++i) values[i] = static_cast<double>(i) / 23.0;
  std::vector<can::Frame> frames;
  can::EncodeProximityReport(values, frames);
  REQUIRE(frames.size() == can::kProximityFrames);
  for (std::size_t g = 0; g < frames.size(); ++g) {
    CHECK(frames[g].id == 0x200 + g);
    CHECK(frames[g].dlc == 8);
  }
  OpenSensor<CCI_FootBotProximitySensor> proximity;
  OpenSensor<CCI_FootBotLightSensor> light;
  for (const auto& f : frames) {
    CHECK(can::Decode(f, proximity));
    CHECK_FALSE(can::Decode(f, light));
  }
  for (std::size_t i = 0; i < 24; ++i) {
    CHECK(std::abs(proximity.GetReadings()[i].value - values[i]) <= 0.5 / 65535.0);
    // The angles are the CCI's layout, not bus data.
    CHECK(proximity.GetReadings()[i].angle.Value() == CCI_FootBotProximitySensor::SensorAngle(i).Value());
  }

  frames.clear();
  can::EncodeLightReport(values, frames);
  CHECK(frames.front().id == 0x210);
  for (const auto& f : frames) CHECK(can::Decode(f, light));
  CHECK(std::abs(light.GetReadings()[23].value - 1.0) < 1e-12);

  std::array<double, 8> ground{0, 1, 0.25, 0.5, 0.75, 1, 0, 0.125};
  frames.clear();
  can::EncodeMotorGroundReport(ground, frames);
  REQUIRE(frames.size() == can::kMotorGroundFrames);
  CHECK(frames[1].id == 0x221);
  OpenSensor<CCI_FootBotMotorGroundSensor> motor_ground;
  for (const auto& f : frames) CHECK(can::Decode(f, motor_ground));
  CHECK(std::abs(motor_ground.GetReadings()[7].value - 0.125) <= 0.5 / 65535.0);

  CCI_DifferentialSteeringSensor::Reading odometry;
  odometry.velocity_left_cm_s = 5.0;
  odometry.velocity_right_cm_s = -5.0;
  odometry.distance_left_cm = 0.5;
  odometry.distance_right_cm = -0.5;
  const can::Frame o = can::EncodeOdometryReport(odometry);
  CHECK(o.id == 0x230);
  OpenSensor<CCI_DifferentialSteeringSensor> wheels;
  CHECK(can::Decode(o, wheels));
  CHECK(wheels.GetReading().velocity_right_cm_s == -5.0);
  CHECK(wheels.GetReading().distance_left_cm == 0.5);

  CCI_BatterySensor::Reading charge;
  charge.available_charge = 0.5;
  charge.time_left_s = -1;
  const can::Frame c = can::EncodeBatteryReport(charge);
  CHECK(c.id == 0x240);
  CHECK(c.dlc == 4);
  OpenSensor<CCI_BatterySensor> battery;
  CHECK(can::Decode(c, battery));
  CHECK(std::abs(battery.GetReading().available_charge - 0.5) < 1e-4);
  CHECK(battery.GetReading().time_left_s == -1.0);
}

TEST_CASE("can: a frame of the right id but the wrong length is a clear error", "[can]") {
  can::Frame f;
  f.id = 0x203;
  f.dlc = 6;
  OpenSensor<CCI_FootBotProximitySensor> proximity;
  try {
    can::Decode(f, proximity);
    FAIL("expected a HilError");
  } catch (const HilError& e) {
    CHECK_THAT(std::string(e.what()), ContainsSubstring("CAN frame 0x203 (proximity) has 6 data bytes, expected 8"));
  }
  f.id = 0x110;
  f.dlc = 5;
  CCI_LEDsActuator leds;
  leds.Resize(12);
  CHECK_THROWS_AS(can::Decode(f, leds), HilError);
}
