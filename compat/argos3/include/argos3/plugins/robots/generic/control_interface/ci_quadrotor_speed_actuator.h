#pragma once
// A flying robot's velocity controller (swarmanoid's eyebot_flight actuator, velocity mode), m/s.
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


class CCI_QuadRotorSpeedActuator : public CCI_Actuator {
 public:
  ~CCI_QuadRotorSpeedActuator() override = default;
  virtual void SetLinearVelocity(const CVector3& c_velocity) = 0;
  virtual void SetRotationalSpeed(const CRadians& c_speed) = 0;
};

}  // namespace argos
