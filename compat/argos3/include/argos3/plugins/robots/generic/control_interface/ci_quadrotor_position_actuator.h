#pragma once
// A flying robot's position controller (swarmanoid's eyebot_flight actuator): the robot flies to the
// target position (m, arena frame) and yaw.
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/byte_array.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector2.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {


class CCI_QuadRotorPositionActuator : public CCI_Actuator {
 public:
  ~CCI_QuadRotorPositionActuator() override = default;
  virtual void SetAbsolutePosition(const CVector3& c_pos) = 0;
  // Relative to the current position, in the arena frame.
  virtual void SetRelativePosition(const CVector3& c_pos) = 0;
  virtual void SetAbsoluteYaw(const CRadians& c_yaw) = 0;
  virtual void SetRelativeYaw(const CRadians& c_yaw) = 0;
};

}  // namespace argos
