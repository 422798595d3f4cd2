#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The eye-bot's 24 light sensors around its frame (ARGoS3's eye-bot has them too): sensor i
// faces (i + 0.5) * 15 degrees counter-clockwise from the front, horizontally. Values in
// [0, 1], 1 = brightest; the model is the foot-bot's (plugins/robots/generic/light_ring.h).
class CCI_EyeBotLightSensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumSensors = 24;
  struct Reading {
    double value = 0.0;    // [0, 1]
    math::Radians angle;   // from the robot's front, counter-clockwise
  };
  using Readings = std::array<Reading, kNumSensors>;

  CCI_EyeBotLightSensor();
  ~CCI_EyeBotLightSensor() override;
  const Readings& GetReadings() const { return readings_; }

 protected:
  Readings readings_;
};

// The robot-side EyeBotLightSensor: its readings, written by the transports and by tests.
template <>
class OpenSensor<CCI_EyeBotLightSensor> final : public CCI_EyeBotLightSensor {
 public:
  Readings& Set() { return readings_; }
};

}  // namespace swarmanoid
