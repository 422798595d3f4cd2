#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// Drives the distance scanner's platform: off, rotating at a speed, or held at an angle.
class CCI_FootBotDistanceScannerActuator : public CCI_Actuator {
 public:
  enum class Mode { kOff, kSpeedControl, kPositionControl };

  ~CCI_FootBotDistanceScannerActuator() override;
  void Enable() { if (mode_ == Mode::kOff) mode_ = Mode::kSpeedControl; }
  void Disable() { mode_ = Mode::kOff; }
  void SetRPM(double rpm) { rpm_ = rpm; mode_ = Mode::kSpeedControl; }
  void SetAngle(math::Radians angle) { angle_ = angle; mode_ = Mode::kPositionControl; }
  Mode GetMode() const { return mode_; }
  double GetRPM() const { return rpm_; }              // revolutions per minute
  math::Radians GetAngle() const { return angle_; }   // from the robot's front
  void Reset() override { mode_ = Mode::kOff; rpm_ = 0; angle_ = math::Radians(0); }

 protected:
  Mode mode_ = Mode::kOff;
  double rpm_ = 0.0;
  math::Radians angle_;
};

}  // namespace swarmanoid
