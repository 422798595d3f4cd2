#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The foot-bot's 24 infrared proximity sensors, in a ring facing out, seen from above:
//
//              front (x)
//           11  ...  1 0
//         12            23
//   left  .      (+)      .  right
//         .               .
//             ...  ...
//
// Sensor i faces angle (i + 0.5) * 15 degrees, counter-clockwise from the robot's front (x axis),
// so sensors 0 and 23 flank the front. Each value is in [0, 1]: 0 when nothing is within range,
// rising to 1 at contact (the simulator's model: 1 - d / range).
class CCI_FootBotProximitySensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumSensors = 24;

  struct Reading {
    double value = 0.0;     // [0, 1]
    math::Radians angle;    // from the robot's front, counter-clockwise
  };
  using Readings = std::array<Reading, kNumSensors>;

  CCI_FootBotProximitySensor();
  ~CCI_FootBotProximitySensor() override;

  const Readings& GetReadings() const { return readings_; }

  // The angle of sensor i of a ring of `count` sensors laid out as above.
  static math::Radians SensorAngle(std::size_t index, std::size_t count = kNumSensors);
  // Unit vectors along each sensor's direction (cos, sin of its angle), computed once: summing
  // value * Direction(i) costs no trigonometry per tick.
  static const std::array<math::Vector2, kNumSensors>& Directions();

 protected:
  Readings readings_;
};

// The robot-side FootBotProximitySensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotProximitySensor> final : public CCI_FootBotProximitySensor {
 public:
  Readings& Set() { return readings_; }
};

}  // namespace swarmanoid
