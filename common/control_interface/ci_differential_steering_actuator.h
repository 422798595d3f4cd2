#pragma once
#include "common/control_interface/ci_sensor.h"

namespace swarmanoid {

// Two wheels on one axis. Speeds are linear velocities of the wheels' rims, in cm/s; positive
// drives forward. The robot turns left when right > left.
class CCI_DifferentialSteeringActuator : public CCI_Actuator {
 public:
  ~CCI_DifferentialSteeringActuator() override;
  void SetLinearVelocity(double left_cm_s, double right_cm_s) {
    left_cm_s_ = left_cm_s;
    right_cm_s_ = right_cm_s;
  }
  double LeftVelocity() const { return left_cm_s_; }    // cm/s
  double RightVelocity() const { return right_cm_s_; }  // cm/s
  void Reset() override { left_cm_s_ = right_cm_s_ = 0.0; }

 protected:
  double left_cm_s_ = 0.0;
  double right_cm_s_ = 0.0;
};

}  // namespace swarmanoid
