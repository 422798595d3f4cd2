#pragma once
// SetWheelsSpeedFromVector: drive along a 2D vector given in the robot frame (x = front,
// y = left). The vector's length is the speed in cm/s, capped at max_speed_cm_s; its angle θ is
// where to go. With k = clamp(θ / 90°, −1, 1) the wheels are
//
//   left  = s · clamp(1 − 2k, −1, 1)      θ = 0      both wheels at s (straight)
//   right = s · clamp(1 + 2k, −1, 1)      θ = ±45°   one wheel stopped (pivot)
//                                         |θ| ≥ 90°  wheels opposite (turn in place)
//
// Three versions: no reverse (the above: never drives backwards), with reverse (a target behind
// the robot is approached backwards, rear first), reverse only (always rear first).
#include "common/robots/footbot/ci_footbot_state.h"
#include "common/math/vectors.h"

namespace swarmanoid::behaviors {

enum class WheelsMode { kNoReverse, kWithReverse, kReverseOnly };

// The wheel velocities (cm/s) for going towards `direction` (robot frame) at `speed_cm_s`: the
// same rule without building a vector (no trigonometry), for callers that already have the angle.
CCI_FootBotState::WheelVelocities WheelsSpeedFromDirection(double speed_cm_s, math::Radians direction,
                                                           WheelsMode mode);

// The wheel velocities (cm/s) for `vector`, without writing them.
CCI_FootBotState::WheelVelocities WheelsSpeedFromVector(const math::Vector2& vector,
                                                        double max_speed_cm_s, WheelsMode mode);

void SetWheelsSpeedFromVector(CCI_FootBotState& state, const math::Vector2& vector,
                              double max_speed_cm_s);
void SetWheelsSpeedFromVectorWithReverse(CCI_FootBotState& state, const math::Vector2& vector,
                                         double max_speed_cm_s);
void SetWheelsSpeedFromVectorReverseOnly(CCI_FootBotState& state, const math::Vector2& vector,
                                         double max_speed_cm_s);

}  // namespace swarmanoid::behaviors
