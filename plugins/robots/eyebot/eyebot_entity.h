#pragma once
// The eye-bot's geometry and the state its devices share. Heights are above the body's base
// (the bottom of its legs), angles counter-clockwise.
//
//   side view (m)                              top view (x = front)
//
//   0.20 ________________ top: magnet              rotors, 0.25 m from the axis
//        |  rotors  ---- |                          o     o
//   0.10 |==== scanner ==|  two IR sensors,            \ /      scanner: two opposite sensors
//        |   frame       |  opposite, rotating         [ ]      turning about the axis
//   0.00 |__legs__o______|  base                       / \  (arms)
//  -0.01          * RGB light (seen from below)     o     o
//        pan-tilt camera at the base, looking down (tilt 0) or up to sideways (tilt pi/2)
//
// The body is a cylinder of radius 0.25 m (the rotors' reach) and height 0.20 m. The bottom
// RGB light is LED 0 of the entity's LED ring, so every camera that looks at LEDs (the foot-
// bot's ceiling camera) sees it.
#include "common/math/angles.h"
#include "common/utility/errors.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::eyebot {

inline constexpr double kBodyRadius = 0.25;     // m
inline constexpr double kBodyHeight = 0.20;     // m
inline constexpr double kMass = 0.8;            // kg
inline constexpr double kLightOffset = -0.01;   // m: the RGB light, below the base
inline constexpr double kScannerHeight = 0.10;  // m
inline constexpr double kMaxTilt = math::kPi / 2;  // rad from straight down
inline constexpr double kPanTiltSpeed = 3.0;    // rad/s

// The pan-tilt camera's joints (actuator moves, sensor reads).
struct CameraPart : sim::ValuePart<CameraPart> {
  ~CameraPart() override;
  math::Radians pan;   // rad, about the vertical axis from the eye-bot's front, CCW
  math::Radians tilt;  // rad from straight down, [0, pi/2]
};

// The distance scanner's turntable (actuator commands, sensor turns it and reads).
struct ScannerPart : sim::ValuePart<ScannerPart> {
  ~ScannerPart() override;
  bool enabled = false;
  double rpm = 60.0;   // rotations per minute, > 0 CCW
  math::Radians angle;  // rad, sensor 0's direction from the eye-bot's front
};

template <typename T>
T& RequirePart(sim::Entity& robot, const char* device) {
  T* part = robot.FindPart<T>();
  if (!part) throw InputError("the " + robot.Type() + " has nothing for <" + device + "> to work with");
  return *part;
}

}  // namespace swarmanoid::plugins::eyebot
