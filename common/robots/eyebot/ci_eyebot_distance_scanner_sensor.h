#pragma once
#include <vector>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The eye-bot's horizontal distance scanner: readings of the last tick, keyed by angle.
class CCI_EyeBotDistanceScannerSensor : public CCI_Sensor {
 public:
  static constexpr double kNoObstacle = -1.0;
  struct Reading {
    math::Radians angle;              // from the robot's front, counter-clockwise
    double distance_m = kNoObstacle;  // metres, or kNoObstacle
  };
  ~CCI_EyeBotDistanceScannerSensor() override;
  const std::vector<Reading>& GetReadings() const { return readings_; }

 protected:
  std::vector<Reading> readings_;
};

// The scanner's rotation: two opposite infrared triangulation sensors on a turntable. Off, it
// measures nothing; on, it turns at the set speed and reports what both sensors swept.
class CCI_EyeBotDistanceScannerActuator : public CCI_Actuator {
 public:
  ~CCI_EyeBotDistanceScannerActuator() override;
  void Enable() { enabled_ = true; }
  void Disable() { enabled_ = false; }
  void SetRPM(double rpm) { rpm_ = rpm; }  // rotations per minute, > 0 counter-clockwise
  bool IsEnabled() const { return enabled_; }
  double GetRPM() const { return rpm_; }
  void Reset() override {
    enabled_ = false;
    rpm_ = 60.0;
  }

 protected:
  bool enabled_ = false;
  double rpm_ = 60.0;
};

// The robot-side EyeBotDistanceScannerSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_EyeBotDistanceScannerSensor> final : public CCI_EyeBotDistanceScannerSensor {
 public:
  std::vector<Reading>& Set() { return readings_; }
};

}  // namespace swarmanoid
