#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The hand-bot's head and two arms, seen from above (x = front):
//
//        left arm  \   /  right arm       (aperture: angle of each arm from the front axis,
//                   [H]                     0 = folded along x, pi/2 = spread sideways)
//
// The head rotates about the vertical axis (turning both arms with respect to the body); each
// arm opens independently and extends along itself, from retracted (0) to kMaxExtension.
class CCI_HandBotArmsActuator : public CCI_Actuator {
 public:
  static constexpr double kMaxExtension = 0.12;  // m

  ~CCI_HandBotArmsActuator() override;
  void SetHeadRotation(math::Radians angle) { head_rotation_ = angle; }
  void SetArmsAperture(math::Radians left, math::Radians right) {
    left_aperture_ = left;
    right_aperture_ = right;
  }
  math::Radians GetHeadRotation() const { return head_rotation_; }   // CCW from the body's front
  math::Radians GetLeftAperture() const { return left_aperture_; }   // radians, [0, pi/2]
  math::Radians GetRightAperture() const { return right_aperture_; } // radians, [0, pi/2]
  // Each arm's extension (m, [0, kMaxExtension]; the simulator clamps).
  void SetArmsExtension(double left_m, double right_m) {
    left_extension_m_ = left_m;
    right_extension_m_ = right_m;
  }
  double GetLeftExtension() const { return left_extension_m_; }    // m
  double GetRightExtension() const { return right_extension_m_; }  // m
  void Reset() override {
    head_rotation_ = left_aperture_ = right_aperture_ = math::Radians(0);
    left_extension_m_ = right_extension_m_ = 0.0;
  }

 protected:
  math::Radians head_rotation_, left_aperture_, right_aperture_;
  double left_extension_m_ = 0.0, right_extension_m_ = 0.0;
};

// Where the head and arms are (their encoders): the commands of CCI_HandBotArmsActuator are
// reached at the joints' limited speeds.
class CCI_HandBotArmsSensor : public CCI_Sensor {
 public:
  struct Reading {
    math::Radians head_rotation;                  // radians CCW from the body's front
    math::Radians left_aperture, right_aperture;  // radians, [0, pi/2]
    double left_extension_m = 0.0, right_extension_m = 0.0;  // m, [0, kMaxExtension]
  };
  ~CCI_HandBotArmsSensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The robot-side HandBotArmsSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_HandBotArmsSensor> final : public CCI_HandBotArmsSensor {
 public:
  Reading& Set() { return reading_; }
};

}  // namespace swarmanoid
