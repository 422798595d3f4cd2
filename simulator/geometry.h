#pragma once
// 2D geometry of the footprints: rays and circles against circles and oriented boxes.
// Everything in metres, in the arena frame.
#include <cmath>
#include <limits>

#include "common/math/vectors.h"

namespace swarmanoid::sim::geometry {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Distance along a ray (origin o, unit direction d) to a circle, or kNoHit. A ray starting
// inside the circle hits at 0.
inline double RayCircle(const math::Vector2& o, const math::Vector2& d, const math::Vector2& c,
                        double r) {
  const math::Vector2 m = o - c;
  const double b = m.dot(d);
  const double cc = m.squaredNorm() - r * r;
  if (cc <= 0.0) return 0.0;
  if (b > 0.0) return kNoHit;
  const double disc = b * b - cc;
  if (disc < 0.0) return kNoHit;
  return -b - std::sqrt(disc);
}

// Distance along a ray to a box centred at c, rotated by (cos, sin), with half extents (hx, hy).
inline double RayBox(const math::Vector2& o, const math::Vector2& d, const math::Vector2& c,
                     double cos_yaw, double sin_yaw, double hx, double hy) {
  // Into the box frame.
  const math::Vector2 rel = o - c;
  const double ox = cos_yaw * rel.x() + sin_yaw * rel.y();
  const double oy = -sin_yaw * rel.x() + cos_yaw * rel.y();
  const double dx = cos_yaw * d.x() + sin_yaw * d.y();
  const double dy = -sin_yaw * d.x() + cos_yaw * d.y();
  double t_min = 0.0, t_max = kNoHit;
  const double o_[2] = {ox, oy}, d_[2] = {dx, dy}, h_[2] = {hx, hy};
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d_[i]) < 1e-15) {
      if (o_[i] < -h_[i] || o_[i] > h_[i]) return kNoHit;
    } else {
      double t1 = (-h_[i] - o_[i]) / d_[i];
      double t2 = (h_[i] - o_[i]) / d_[i];
      if (t1 > t2) std::swap(t1, t2);
      if (t1 > t_min) t_min = t1;
      if (t2 < t_max) t_max = t2;
      if (t_min > t_max) return kNoHit;
    }
  }
  return t_min;
}

// Squared distance from point p to the box (0 inside).
inline double PointBoxDistanceSquared(const math::Vector2& p, const math::Vector2& c,
                                      double cos_yaw, double sin_yaw, double hx, double hy) {
  const math::Vector2 rel = p - c;
  const double lx = cos_yaw * rel.x() + sin_yaw * rel.y();
  const double ly = -sin_yaw * rel.x() + cos_yaw * rel.y();
  const double ex = std::max(std::abs(lx) - hx, 0.0);
  const double ey = std::max(std::abs(ly) - hy, 0.0);
  return ex * ex + ey * ey;
}

// Do two boxes overlap? (separating axis theorem on the four edge normals)
bool BoxesOverlap(const math::Vector2& c1, double cos1, double sin1, double hx1, double hy1,
                  const math::Vector2& c2, double cos2, double sin2, double hx2, double hy2);

}  // namespace swarmanoid::sim::geometry
