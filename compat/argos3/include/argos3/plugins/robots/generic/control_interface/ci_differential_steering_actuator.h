#pragma once
// The two wheels' linear speeds, cm/s (swarmanoid's differential_steering actuator).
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


class CCI_DifferentialSteeringActuator : public CCI_Actuator {
 public:
  ~CCI_DifferentialSteeringActuator() override = default;
  // cm/s; positive drives forward.
  virtual void SetLinearVelocity(Real f_left_velocity, Real f_right_velocity) = 0;
};

}  // namespace argos
