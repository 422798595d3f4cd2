#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"

namespace swarmanoid {

// Odometry of a two-wheeled robot: the wheels' measured velocities and the distance each rolled
// during the last tick.
class CCI_DifferentialSteeringSensor : public CCI_Sensor {
 public:
  struct Reading {
    double velocity_left_cm_s = 0.0;   // cm/s
    double velocity_right_cm_s = 0.0;  // cm/s
    double distance_left_cm = 0.0;     // cm during the last tick
    double distance_right_cm = 0.0;    // cm during the last tick
    double axle_length_cm = 0.0;       // cm between the wheels
  };
  ~CCI_DifferentialSteeringSensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The robot-side DifferentialSteeringSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_DifferentialSteeringSensor> final : public CCI_DifferentialSteeringSensor {
 public:
  Reading& Set() { return reading_; }
};

}  // namespace swarmanoid
