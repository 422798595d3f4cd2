#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The 4 contact ground sensors on the foot-bot's base (front-left, back-left, back-right,
// front-right, counter-clockwise from the front). Each reading: 0 black, 1 white.
class CCI_FootBotBaseGroundSensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumSensors = 4;
  struct Reading {
    double value = 0.0;    // [0, 1], 0 = black, 1 = white
    math::Vector2 offset_m = math::Vector2::Zero();  // metres, in the robot frame
  };
  using Readings = std::array<Reading, kNumSensors>;

  ~CCI_FootBotBaseGroundSensor() override;
  const Readings& GetReadings() const { return readings_; }

 protected:
  Readings readings_;
};

// The robot-side FootBotBaseGroundSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotBaseGroundSensor> final : public CCI_FootBotBaseGroundSensor {
 public:
  Readings& Set() { return readings_; }
};

}  // namespace swarmanoid
