#pragma once
// Geometry on Eigen. Positions in metres unless a name says otherwise.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/math/angles.h"

namespace swarmanoid::math {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Quaternion = Eigen::Quaterniond;

// The angle of a 2D vector, (-pi, pi].
inline Radians Angle(const Vector2& v) { return Radians(std::atan2(v.y(), v.x())); }

// A 2D vector of given length and angle.
inline Vector2 FromPolar(double length, Radians angle) {
  return Vector2(length * angle.Cos(), length * angle.Sin());
}

inline Vector2 Rotate(const Vector2& v, Radians angle) {
  const double c = angle.Cos(), s = angle.Sin();
  return Vector2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// Orientation from yaw (about z), pitch (about y), roll (about x), applied in that order (ZYX).
inline Quaternion FromEuler(Radians yaw, Radians pitch, Radians roll) {
  return Quaternion(Eigen::AngleAxisd(yaw.Value(), Vector3::UnitZ()) *
                    Eigen::AngleAxisd(pitch.Value(), Vector3::UnitY()) *
                    Eigen::AngleAxisd(roll.Value(), Vector3::UnitX()));
}

// The yaw of an orientation: the heading of its x axis projected on the ground plane.
inline Radians Yaw(const Quaternion& q) {
  const Vector3 x = q * Vector3::UnitX();
  return Radians(std::atan2(x.y(), x.x()));
}

}  // namespace swarmanoid::math
