#pragma once
// Angles are types: Radians and Degrees cannot be mixed without an explicit conversion.
// Normalisation maps to (-pi, pi] (signed) or [0, 2pi) (unsigned).
#include <cmath>
#include <numbers>

namespace swarmanoid::math {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

class Degrees;

class Radians {
 public:
  constexpr Radians() = default;
  constexpr explicit Radians(double value) : value_(value) {}
  explicit Radians(const Degrees& d);

  constexpr double Value() const { return value_; }
  double Sin() const { return std::sin(value_); }
  double Cos() const { return std::cos(value_); }

  // To (-pi, pi].
  Radians SignedNormalized() const {
    double v = std::remainder(value_, kTwoPi);  // in [-pi, pi]
    if (v <= -kPi) v += kTwoPi;
    return Radians(v);
  }
  // To [0, 2pi).
  Radians UnsignedNormalized() const {
    double v = std::fmod(value_, kTwoPi);
    if (v < 0.0) v += kTwoPi;
    if (v >= kTwoPi) v = 0.0;
    return Radians(v);
  }

  constexpr Radians operator+(Radians o) const { return Radians(value_ + o.value_); }
  constexpr Radians operator-(Radians o) const { return Radians(value_ - o.value_); }
  constexpr Radians operator-() const { return Radians(-value_); }
  constexpr Radians operator*(double k) const { return Radians(value_ * k); }
  constexpr Radians operator/(double k) const { return Radians(value_ / k); }
  Radians& operator+=(Radians o) { value_ += o.value_; return *this; }
  Radians& operator-=(Radians o) { value_ -= o.value_; return *this; }
  constexpr auto operator<=>(const Radians&) const = default;

 private:
  double value_ = 0.0;
};

class Degrees {
 public:
  constexpr Degrees() = default;
  constexpr explicit Degrees(double value) : value_(value) {}
  explicit Degrees(const Radians& r) : value_(r.Value() * 180.0 / kPi) {}
  constexpr double Value() const { return value_; }
  constexpr Degrees operator+(Degrees o) const { return Degrees(value_ + o.value_); }
  constexpr Degrees operator-(Degrees o) const { return Degrees(value_ - o.value_); }
  constexpr auto operator<=>(const Degrees&) const = default;

 private:
  double value_ = 0.0;
};

inline Radians::Radians(const Degrees& d) : value_(d.Value() * kPi / 180.0) {}

inline Radians ToRadians(Degrees d) { return Radians(d); }
inline Degrees ToDegrees(Radians r) { return Degrees(r); }

// Smallest signed difference a - b, in (-pi, pi].
inline Radians AngleDifference(Radians a, Radians b) { return (a - b).SignedNormalized(); }

}  // namespace swarmanoid::math
