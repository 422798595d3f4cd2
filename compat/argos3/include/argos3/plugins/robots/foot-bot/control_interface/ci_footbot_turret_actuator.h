#pragma once
// The foot-bot's turret (swarmanoid's footbot_turret): passive, position control (a rotation
// from the front, CCW) or speed control.
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector2.h>

namespace argos {


class CCI_FootBotTurretActuator : public CCI_Actuator {
 public:
  enum ETurretModes { MODE_OFF, MODE_PASSIVE, MODE_SPEED_CONTROL, MODE_POSITION_CONTROL };

  ~CCI_FootBotTurretActuator() override = default;
  virtual void SetRotation(const CRadians& c_angle) = 0;
  // rad/s.
  virtual void SetRotationSpeed(SInt32 n_speed_pulses) = 0;
  virtual void SetMode(ETurretModes e_mode) = 0;
  void SetActiveWithRotation(const CRadians& c_angle) {
    SetMode(MODE_POSITION_CONTROL);
    SetRotation(c_angle);
  }
  void SetSpeedControlMode() { SetMode(MODE_SPEED_CONTROL); }
  void SetPositionControlMode() { SetMode(MODE_POSITION_CONTROL); }
  void SetPassiveMode() { SetMode(MODE_PASSIVE); }
};

}  // namespace argos
