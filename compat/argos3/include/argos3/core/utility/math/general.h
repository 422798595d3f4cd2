#pragma once
// ARGoS3's small numeric helpers: Abs, Min, Max, Sign, Square, Floor, Ceil, Round, the
// double comparisons, Interpolate, and the Sqrt/Log/Exp/Mod names (functions here, not the
// macros ARGoS3 defines, so that they cannot collide with other libraries' names).
#include <cmath>
#include <utility>
#include <vector>

#include <argos3/core/utility/datatypes/datatypes.h>

namespace argos {

#define ARGOS_PI 3.14159265358979323846264338327950288

template <typename T>
T Abs(const T& t_v) {
  return t_v > T(0) ? t_v : -t_v;
}
inline SInt32 Abs(SInt32 n_v) { return n_v > 0 ? n_v : -n_v; }
inline Real Abs(Real f_v) { return std::fabs(f_v); }

inline Real Sqrt(Real f_v) { return std::sqrt(f_v); }
inline Real Log(Real f_v) { return std::log(f_v); }
inline Real Exp(Real f_v) { return std::exp(f_v); }
inline Real Mod(Real f_x, Real f_y) { return std::fmod(f_x, f_y); }

template <typename T>
T Min(const T& t_v1, const T& t_v2) {
  return t_v1 < t_v2 ? t_v1 : t_v2;
}
template <typename T>
T& Min(T& t_v1, T& t_v2) {
  return t_v1 < t_v2 ? t_v1 : t_v2;
}
template <typename T>
T Max(const T& t_v1, const T& t_v2) {
  return t_v1 > t_v2 ? t_v1 : t_v2;
}
template <typename T>
T& Max(T& t_v1, T& t_v2) {
  return t_v1 > t_v2 ? t_v1 : t_v2;
}
// -1, 0 or 1.
template <typename T>
SInt32 Sign(const T& t_v) {
  return t_v > T(0) ? 1 : (t_v < T(0) ? -1 : 0);
}
template <typename T>
T Square(const T& t_v) {
  return t_v * t_v;
}

inline SInt32 Floor(Real f_value) { return static_cast<SInt32>(std::floor(f_value)); }
inline SInt32 Ceil(Real f_value) { return static_cast<SInt32>(std::ceil(f_value)); }
// Half away from zero.
inline SInt32 Round(Real f_value) { return static_cast<SInt32>(std::round(f_value)); }
inline SInt32 RoundClosestToZero(Real f_value) { return static_cast<SInt32>(std::trunc(f_value)); }

inline bool DoubleEqAbsolute(Real f_value1, Real f_value2, Real f_epsilon) {
  return Abs(f_value1 - f_value2) <= f_epsilon * Max(Abs(f_value1), Abs(f_value2));
}
inline bool DoubleEq(Real f_value1, Real f_value2) {
  return Abs(f_value1 - f_value2) <= 1e-9 * Max(1.0, Max(Abs(f_value1), Abs(f_value2)));
}

// Linear interpolation of the points (x, y), sorted by x; clamped beyond both ends.
inline Real Interpolate(Real f_x, const std::vector<std::pair<Real, Real>>& c_points) {
  if (c_points.empty()) return 0;
  if (f_x <= c_points.front().first) return c_points.front().second;
  for (std::size_t i = 1; i < c_points.size(); ++i) {
    const auto& a = c_points[i - 1];
    const auto& b = c_points[i];
    if (f_x <= b.first) {
      const Real span = b.first - a.first;
      return span > 0 ? a.second + (b.second - a.second) * (f_x - a.first) / span : b.second;
    }
  }
  return c_points.back().second;
}

}  // namespace argos
