#include "simulator/geometry.h"

namespace swarmanoid::sim::geometry {

bool BoxesOverlap(const math::Vector2& c1, double cos1, double sin1, double hx1, double hy1,
                  const math::Vector2& c2, double cos2, double sin2, double hx2, double hy2) {
  const math::Vector2 axes[4] = {{cos1, sin1}, {-sin1, cos1}, {cos2, sin2}, {-sin2, cos2}};
  const math::Vector2 u1(cos1, sin1), v1(-sin1, cos1), u2(cos2, sin2), v2(-sin2, cos2);
  const math::Vector2 delta = c2 - c1;
  for (const auto& a : axes) {
    const double r1 = hx1 * std::abs(a.dot(u1)) + hy1 * std::abs(a.dot(v1));
    const double r2 = hx2 * std::abs(a.dot(u2)) + hy2 * std::abs(a.dot(v2));
    if (std::abs(delta.dot(a)) >= r1 + r2) return false;
  }
  return true;
}

}  // namespace swarmanoid::sim::geometry
