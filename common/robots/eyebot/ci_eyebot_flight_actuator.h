#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The eye-bot's flight controller: the robot flies to a target position and yaw, in the arena
// frame, and hovers there; or it flies at a target velocity (the last call decides the mode).
// The position is that of the base's centre (the bottom of the robot).
class CCI_EyeBotFlightActuator : public CCI_Actuator {
 public:
  enum class Mode { kPosition, kVelocity };

  ~CCI_EyeBotFlightActuator() override;
  void SetTargetPosition(const math::Vector3& position_m) {
    target_position_m_ = position_m;
    mode_ = Mode::kPosition;
  }
  void SetTargetVelocity(const math::Vector3& velocity_m_s) {
    target_velocity_m_s_ = velocity_m_s;
    mode_ = Mode::kVelocity;
  }
  void SetTargetYaw(math::Radians yaw) { target_yaw_ = yaw; }
  const math::Vector3& GetTargetPosition() const { return target_position_m_; }  // metres
  const math::Vector3& GetTargetVelocity() const { return target_velocity_m_s_; }  // m/s
  Mode GetMode() const { return mode_; }
  math::Radians GetTargetYaw() const { return target_yaw_; }  // CCW from the arena's x axis
  void Reset() override {
    target_position_m_.setZero();
    target_velocity_m_s_.setZero();
    target_yaw_ = math::Radians(0);
    mode_ = Mode::kPosition;
  }

 protected:
  math::Vector3 target_position_m_ = math::Vector3::Zero();
  math::Vector3 target_velocity_m_s_ = math::Vector3::Zero();
  math::Radians target_yaw_;
  Mode mode_ = Mode::kPosition;
};

}  // namespace swarmanoid
