#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The e-puck's ground sensor module: 3 infrared sensors under the front of the body, facing
// the floor, seen from above:
//
//            front (x)
//          0    1    2        at x = kOffsetX, y = +kSpacing, 0, -kSpacing (left to right)
//         .-----------.
//        |   e-puck    |
//
// Each reading is the floor's grey level under its sensor: 0 black, 1 white. (The module sits
// at the front edge of the body, its three sensors about a centimetre apart; e-puck.org,
// "Ground sensors".)
class CCI_EPuckGroundSensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumSensors = 3;
  static constexpr double kOffsetX = 0.03;   // m, ahead of the body's axis
  static constexpr double kSpacing = 0.01;   // m, between neighbouring sensors
  struct Reading {
    double value = 0.0;                              // [0, 1], 0 = black, 1 = white
    math::Vector2 offset_m = math::Vector2::Zero();  // metres, in the robot frame
  };
  using Readings = std::array<Reading, kNumSensors>;

  CCI_EPuckGroundSensor();
  ~CCI_EPuckGroundSensor() override;
  const Readings& GetReadings() const { return readings_; }

 protected:
  Readings readings_;
};

// The robot-side EPuckGroundSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_EPuckGroundSensor> final : public CCI_EPuckGroundSensor {
 public:
  Readings& Set() { return readings_; }
};

}  // namespace swarmanoid
