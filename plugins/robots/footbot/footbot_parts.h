#pragma once
// Parts only the foot-bot's own devices (and its drawing) share; the parts other plugins read
// are capability parts in simulator/entity.h: the turret is a GripperMountPart (kinematics2d
// turns the body under it), the beacon a SingleLEDPart (the LED media show it), the LED ring a
// GrippingRingPart too, the gripper's hold a GripperLinkPart.
#include "common/robots/footbot/ci_footbot_distance_scanner_actuator.h"
#include "common/robots/footbot/ci_footbot_gripper_actuator.h"
#include "common/math/angles.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::footbot {

// The gripper's jaws, as the gripper actuator last set them.
struct GripperStatePart : sim::ValuePart<GripperStatePart> {
  math::Radians aperture = CCI_FootBotGripperActuator::kOpen;  // rad, 0 closed, pi/2 open
};

// The distance scanner's platform during the last tick: it turned from `angle_start` to
// `angle_end` (rad, from the robot's front, CCW; not normalised, so that the sweep is the
// plain interval between them).
struct DistanceScannerPart : sim::ValuePart<DistanceScannerPart> {
  CCI_FootBotDistanceScannerActuator::Mode mode = CCI_FootBotDistanceScannerActuator::Mode::kOff;
  double angle_start = 0.0;  // rad
  double angle_end = 0.0;    // rad
};

// The part of type T of a robot, or an InputError saying the robot lacks it.
template <typename T>
T& RequirePart(const sim::Entity& robot, const char* what) {
  T* part = robot.FindPart<T>();
  if (!part) throw InputError("the " + robot.Type() + " has no " + what);
  return *part;
}

}  // namespace swarmanoid::plugins::footbot
