#pragma once
// The CCI devices as numpy sees them: one table, for the module's robot(id).sensors, the per-robot
// Python controllers and the vectorised environment's observation and action rows.
//
//   sensor                 flat row (fixed size: observable by the vectorised environment)
//   footbot_proximity      24 values in [0, 1], sensor i at (i + 0.5) * 15 degrees from the front
//   footbot_light          24 values in [0, 1], the same ring
//   footbot_motor_ground   8 values in [0, 1] (0 black, 1 white)
//   footbot_base_ground    4 values in [0, 1]
//   positioning            x, y, z (m), yaw (rad)
//   differential_steering  left, right velocity (cm/s), left, right distance (cm), axle (cm)
//   battery                available charge [0, 1], time left (s)
//   range_and_bearing      (variable) structured: range (m), bearing, elevation (rad), data (10 B)
//   colored_blob_*         (variable) structured: r, g, b, angle (rad), distance (m)
//
//   actuator               action columns
//   differential_steering  left, right (cm/s)
//   leds                   r, g, b (0-255, every LED of the ring)
#include <cstddef>
#include <string>
#include <vector>

#include "common/control_interface/ci_sensor.h"

namespace swarmanoid::python {

// A sensor's fixed-size flat form: its columns and how to write them; no columns and a null
// `write` when the sensor has none (its readings vary in number, or it is not a known device).
struct FlatSensor {
  std::vector<std::string> columns;
  void (*write)(const CCI_Sensor& sensor, double* out) = nullptr;
};
FlatSensor FlatFormOf(const CCI_Sensor& sensor);

// An actuator's action columns and how a row is applied; none for an actuator the module does
// not drive.
struct ActionColumns {
  std::vector<std::string> columns;
  void (*apply)(CCI_Actuator& actuator, const double* row) = nullptr;
};
ActionColumns ActionColumnsOf(const CCI_Actuator& actuator);

}  // namespace swarmanoid::python
