#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The e-puck's 8 infrared proximity sensors on the rim of its body, seen from above, numbered
// clockwise from the front-right as on the robot (IR0 ... IR7):
//
//                  front (x)
//              7     |     0          sensor i faces SensorAngle(i), CCW from the front:
//         6          |          1       0: -15 deg   1: -45 deg   2: -90 deg   3: -150 deg
//   left  5 -------- + -------- 2       4: 150 deg   5:  90 deg   6:  45 deg   7:   15 deg
//              4           3
//                  back
//
// The angles are the e-puck's published sensor layout (e-puck.org, "IR proximity sensors";
// the same in Cyberbotics' e-puck model, webots_ros2_epuck/driver.py, DISTANCE_SENSOR_ANGLE).
// Each value is in [0, 1]: 0 when nothing is within range (about 4 cm on the robot), rising to
// 1 at contact (the simulator's model: 1 - d / range, as for the foot-bot's ring).
class CCI_EPuckProximitySensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumSensors = 8;

  struct Reading {
    double value = 0.0;   // [0, 1]
    math::Radians angle;  // from the robot's front, counter-clockwise
  };
  using Readings = std::array<Reading, kNumSensors>;

  CCI_EPuckProximitySensor();
  ~CCI_EPuckProximitySensor() override;

  const Readings& GetReadings() const { return readings_; }

  // The direction sensor `index` faces (rad, CCW from the front).
  static math::Radians SensorAngle(std::size_t index);
  // Unit vectors along each sensor's direction: summing value * Direction(i) costs no
  // trigonometry per tick.
  static const std::array<math::Vector2, kNumSensors>& Directions();

 protected:
  Readings readings_;
};

// The robot-side EPuckProximitySensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_EPuckProximitySensor> final : public CCI_EPuckProximitySensor {
 public:
  Readings& Set() { return readings_; }
};

}  // namespace swarmanoid
