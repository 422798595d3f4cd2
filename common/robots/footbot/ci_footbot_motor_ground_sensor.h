#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The 8 ground sensors under the foot-bot's motor base, seen from above (x = front):
//
//        front
//       0     7
//     1         6
//     2         5
//       3     4
//
// Each reading is the ground's grey level under the sensor: 0 black, 1 white.
class CCI_FootBotMotorGroundSensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumSensors = 8;
  struct Reading {
    double value = 0.0;    // [0, 1], 0 = black, 1 = white
    math::Vector2 offset_m = math::Vector2::Zero();  // metres, in the robot frame
  };
  using Readings = std::array<Reading, kNumSensors>;

  ~CCI_FootBotMotorGroundSensor() override;
  const Readings& GetReadings() const { return readings_; }

 protected:
  Readings readings_;
};

// The robot-side FootBotMotorGroundSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotMotorGroundSensor> final : public CCI_FootBotMotorGroundSensor {
 public:
  Readings& Set() { return readings_; }
};

}  // namespace swarmanoid
