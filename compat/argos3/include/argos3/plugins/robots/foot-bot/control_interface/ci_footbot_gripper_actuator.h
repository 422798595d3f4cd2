#pragma once
// The foot-bot's gripper (swarmanoid's footbot_gripper): ARGoS3 says locked with an aperture of
// +-90 degrees and unlocked with 0; locking grips what is in front of the gripper.
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector2.h>

namespace argos {


class CCI_FootBotGripperActuator : public CCI_Actuator {
 public:
  static const CRadians UNLOCKED, LOCKED_POSITIVE, LOCKED_NEGATIVE;

  ~CCI_FootBotGripperActuator() override = default;
  virtual void SetAperture(const CRadians& c_aperture) { m_cAperture = c_aperture; }
  void LockPositive() { SetAperture(LOCKED_POSITIVE); }
  void LockNegative() { SetAperture(LOCKED_NEGATIVE); }
  void Unlock() { SetAperture(UNLOCKED); }
  // Kept for source compatibility (swarmanoid checks every tick).
  virtual void EnableCheckForObjectGrippedRoutine() {}
  virtual void DisableCheckForObjectGrippedRoutine() {}

 protected:
  CRadians m_cAperture;
};

inline const CRadians CCI_FootBotGripperActuator::UNLOCKED(0.0);
inline const CRadians CCI_FootBotGripperActuator::LOCKED_POSITIVE(ARGOS_PI / 2.0);
inline const CRadians CCI_FootBotGripperActuator::LOCKED_NEGATIVE(-ARGOS_PI / 2.0);

}  // namespace argos
