#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The foot-bot's 24 light sensors, laid out as the proximity ring: sensor i faces
// (i + 0.5) * 15 degrees counter-clockwise from the front. Values in [0, 1], 1 = brightest.
class CCI_FootBotLightSensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumSensors = 24;
  struct Reading {
    double value = 0.0;    // [0, 1]
    math::Radians angle;   // from the robot's front, counter-clockwise
  };
  using Readings = std::array<Reading, kNumSensors>;

  CCI_FootBotLightSensor();
  ~CCI_FootBotLightSensor() override;
  const Readings& GetReadings() const { return readings_; }

 protected:
  Readings readings_;
};

// The robot-side FootBotLightSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotLightSensor> final : public CCI_FootBotLightSensor {
 public:
  Readings& Set() { return readings_; }
};

}  // namespace swarmanoid
