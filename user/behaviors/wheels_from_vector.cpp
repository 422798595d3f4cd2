#include "user/behaviors/wheels_from_vector.h"

#include <algorithm>
#include <cmath>

namespace swarmanoid::behaviors {

namespace {

using Wheels = CCI_FootBotState::WheelVelocities;

// Front first, towards θ at speed s.
Wheels Forward(double s, math::Radians theta) {
  const double k = std::clamp(theta.Value() / (math::kPi / 2), -1.0, 1.0);
  return {s * std::clamp(1.0 - 2.0 * k, -1.0, 1.0), s * std::clamp(1.0 + 2.0 * k, -1.0, 1.0)};
}

// Rear first: the forward rule for a robot whose front is its rear. That robot's left wheel is
// our right one, and its forward is our backward.
Wheels Backward(double s, math::Radians theta) {
  const Wheels mirrored = Forward(s, (theta - math::Radians(math::kPi)).SignedNormalized());
  return {-mirrored.right_cm_s, -mirrored.left_cm_s};
}

}  // namespace

Wheels WheelsSpeedFromVector(const math::Vector2& vector, double max_speed_cm_s, WheelsMode mode) {
  const double s = std::min(vector.norm(), std::max(max_speed_cm_s, 0.0));
  return WheelsSpeedFromDirection(s, math::Angle(vector), mode);
}

Wheels WheelsSpeedFromDirection(double s, math::Radians direction, WheelsMode mode) {
  // Most callers pass an angle already in (-pi, pi]: normalise only the others.
  const double d = direction.Value();
  const math::Radians theta = (d > -math::kPi && d <= math::kPi) ? direction : direction.SignedNormalized();
  switch (mode) {
    case WheelsMode::kNoReverse: return Forward(s, theta);
    case WheelsMode::kWithReverse:
      return std::abs(theta.Value()) <= math::kPi / 2 ? Forward(s, theta) : Backward(s, theta);
    case WheelsMode::kReverseOnly: return Backward(s, theta);
  }
  return {};
}

void SetWheelsSpeedFromVector(CCI_FootBotState& state, const math::Vector2& vector,
                              double max_speed_cm_s) {
  const Wheels w = WheelsSpeedFromVector(vector, max_speed_cm_s, WheelsMode::kNoReverse);
  state.SetWheelsVelocity(w.left_cm_s, w.right_cm_s);
}

void SetWheelsSpeedFromVectorWithReverse(CCI_FootBotState& state, const math::Vector2& vector,
                                         double max_speed_cm_s) {
  const Wheels w = WheelsSpeedFromVector(vector, max_speed_cm_s, WheelsMode::kWithReverse);
  state.SetWheelsVelocity(w.left_cm_s, w.right_cm_s);
}

void SetWheelsSpeedFromVectorReverseOnly(CCI_FootBotState& state, const math::Vector2& vector,
                                         double max_speed_cm_s) {
  const Wheels w = WheelsSpeedFromVector(vector, max_speed_cm_s, WheelsMode::kReverseOnly);
  state.SetWheelsVelocity(w.left_cm_s, w.right_cm_s);
}

}  // namespace swarmanoid::behaviors
