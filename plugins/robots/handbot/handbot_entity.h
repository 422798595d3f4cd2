#pragma once
// The hand-bot's geometry and the state its devices share. Heights are above the body's base,
// radii from its vertical axis, angles counter-clockwise.
//
//   top view (x = front)                            side view
//
//     left gripper o         o right gripper          0.30 ____________ top
//                   \       /   arms: from the head,       |   head   |  0.24 arms' pivot,
//                    \     /    at +-aperture from the     |  o----o--|--> arms   head camera
//                     \   /     head's front; length       |   LEDs   |  0.12 LED ring
//                    .-[H]-.    kArmLength + extension     |==========|  0.07-0.13 gripping ring
//                   /       \   (the head turns both       |__________|  0.00 base
//                  | 12 LEDs |   arms about the body's
//                   \       /    axis)
//                    '-----'    LED i at (i + 0.5) * 30 degrees from the front
//
// The body is a cylinder (radius 0.13 m, height 0.30 m) that foot-bots grip by its ring; the
// hand-bot has no wheels: on the ground it moves only when carried. Its rope launcher, on the
// top, shoots a magnet to the ceiling and winds the rope to climb.
#include <cstdint>

#include "common/math/angles.h"
#include "common/math/vectors.h"
#include "common/utility/errors.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::handbot {

inline constexpr double kBodyRadius = 0.13;     // m
inline constexpr double kBodyHeight = 0.30;     // m
inline constexpr double kMass = 2.5;            // kg
inline constexpr int kNumLEDs = 12;
inline constexpr double kLEDRingRadius = 0.13;  // m
inline constexpr double kLEDRingHeight = 0.12;  // m
inline constexpr double kRingRadius = 0.13;     // m: the gripping ring, at the body's rim
inline constexpr double kRingBottom = 0.07;     // m
inline constexpr double kRingTop = 0.13;        // m
inline constexpr double kHeadHeight = 0.24;     // m: the arms' pivot and the head camera
inline constexpr double kArmLength = 0.16;      // m: head axis to gripper, arms retracted
inline constexpr double kArmSideOffset = 0.04;  // m: each arm's root beside the head's axis
inline constexpr double kGripperRadius = 0.02;  // m: the proximity sensors sit on this rim
// Joint limits and speeds.
inline constexpr double kMaxAperture = math::kPi / 2;  // rad
inline constexpr double kMaxHeadRotation = math::kPi;  // rad, either way
inline constexpr double kHeadSpeed = 1.0;              // rad/s
inline constexpr double kApertureSpeed = 1.0;          // rad/s
inline constexpr double kExtensionSpeed = 0.05;        // m/s
inline constexpr double kGripperRotationSpeed = 2.0;   // rad/s
inline constexpr double kGripperApertureSpeed = 2.0;   // rad/s

// Where the head, arms and grippers are (the arms actuator moves them, sensors read them).
struct JointsPart : sim::ValuePart<JointsPart> {
  ~JointsPart() override;
  math::Radians head_rotation;                  // rad from the body's front
  math::Radians aperture[2];                    // rad, [0, pi/2]; [0] left, [1] right
  double extension_m[2] = {0.0, 0.0};           // m, [0, CCI_HandBotArmsActuator::kMaxExtension]
  math::Radians gripper_rotation[2];            // rad about each arm's axis
  math::Radians gripper_aperture[2] = {math::Radians(math::kPi / 2), math::Radians(math::kPi / 2)};
};

// The rope launcher's state (its actuator runs it, its sensor reads it).
struct RopePart : sim::ValuePart<RopePart> {
  ~RopePart() override;
  enum class State : std::uint8_t { kRewound, kLaunching, kAttached, kRewinding };
  State state = State::kRewound;
  double length_m = 0.0;            // m, launcher to magnet
  double length_at_attach_m = 0.0;  // m, when the magnet caught the ceiling
};

// The horizontal direction of arm `side` (0 left, 1 right) in the arena frame.
math::Radians ArmHeading(const sim::BodyPart& body, const JointsPart& joints, int side);
// The centre of gripper `side` in the arena frame (m).
math::Vector3 GripperPosition(const sim::BodyPart& body, const JointsPart& joints, int side);
// The top of the body, where the rope launcher is (m, arena frame).
inline double LauncherHeight(const sim::BodyPart& body) { return body.position.z() + kBodyHeight; }

// A part the hand-bot type always adds; InputError naming the device if the robot lacks it.
template <typename T>
T& RequirePart(sim::Entity& robot, const char* device) {
  T* part = robot.FindPart<T>();
  if (!part) throw InputError("the " + robot.Type() + " has nothing for <" + device + "> to work with");
  return *part;
}

}  // namespace swarmanoid::plugins::handbot
