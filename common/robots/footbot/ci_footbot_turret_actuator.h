#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The foot-bot's turret (which carries the gripper), rotating about the robot's vertical axis.
// Off (passive: it turns freely), position control (hold an angle) or speed control.
class CCI_FootBotTurretActuator : public CCI_Actuator {
 public:
  enum class Mode { kOff, kPositionControl, kSpeedControl };

  ~CCI_FootBotTurretActuator() override;
  void SetRotation(math::Radians angle) { rotation_ = angle; mode_ = Mode::kPositionControl; }
  void SetRotationSpeed(double rad_s) { speed_rad_s_ = rad_s; mode_ = Mode::kSpeedControl; }
  void SetPassive() { mode_ = Mode::kOff; }
  Mode GetMode() const { return mode_; }
  math::Radians GetRotation() const { return rotation_; }  // from the robot's front, CCW
  double GetRotationSpeed() const { return speed_rad_s_; } // rad/s, positive CCW
  void Reset() override { mode_ = Mode::kOff; rotation_ = math::Radians(0); speed_rad_s_ = 0; }

 protected:
  Mode mode_ = Mode::kOff;
  math::Radians rotation_;
  double speed_rad_s_ = 0.0;
};

// The turret's angle as its encoder measures it.
class CCI_FootBotTurretEncoderSensor : public CCI_Sensor {
 public:
  ~CCI_FootBotTurretEncoderSensor() override;
  math::Radians GetRotation() const { return rotation_; }  // from the robot's front, CCW

 protected:
  math::Radians rotation_;
};

// The robot-side FootBotTurretEncoderSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotTurretEncoderSensor> final : public CCI_FootBotTurretEncoderSensor {
 public:
  void Set(math::Radians rotation) { rotation_ = rotation; }
};

}  // namespace swarmanoid
