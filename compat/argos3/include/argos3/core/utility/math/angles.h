#pragma once
// CRadians and CDegrees: angles as types, with ARGoS3's operators, normalisations (signed:
// [-pi, pi), unsigned: [0, 2 pi)), conversions and trigonometry. Read from text as a number
// (CRadians in radians, CDegrees in degrees).
#include <cmath>
#include <istream>
#include <ostream>

#include <argos3/core/utility/datatypes/datatypes.h>
#include <argos3/core/utility/math/general.h>
#include <argos3/core/utility/math/range.h>

namespace argos {

class CDegrees;

class CRadians {
 public:
  constexpr CRadians() : m_fValue(0.0) {}
  constexpr explicit CRadians(Real f_value) : m_fValue(f_value) {}

  void FromValueInDegrees(Real f_value) { m_fValue = f_value * ARGOS_PI / 180.0; }
  Real GetValue() const { return m_fValue; }
  Real GetAbsoluteValue() const { return std::fabs(m_fValue); }
  void SetValue(Real f_value) { m_fValue = f_value; }

  // To [-pi, pi).
  CRadians& SignedNormalize() {
    m_fValue = std::fmod(m_fValue + ARGOS_PI, 2.0 * ARGOS_PI);
    if (m_fValue < 0.0) m_fValue += 2.0 * ARGOS_PI;
    m_fValue -= ARGOS_PI;
    return *this;
  }
  // To [0, 2 pi).
  CRadians& UnsignedNormalize() {
    m_fValue = std::fmod(m_fValue, 2.0 * ARGOS_PI);
    if (m_fValue < 0.0) m_fValue += 2.0 * ARGOS_PI;
    if (m_fValue >= 2.0 * ARGOS_PI) m_fValue = 0.0;
    return *this;
  }
  CRadians& Negate() {
    m_fValue = -m_fValue;
    return *this;
  }

  CRadians& operator+=(const CRadians& c) { m_fValue += c.m_fValue; return *this; }
  CRadians& operator-=(const CRadians& c) { m_fValue -= c.m_fValue; return *this; }
  CRadians& operator*=(Real f) { m_fValue *= f; return *this; }
  CRadians& operator/=(Real f) { m_fValue /= f; return *this; }
  CRadians operator+() const { return *this; }
  CRadians operator-() const { return CRadians(-m_fValue); }
  CRadians operator+(const CRadians& c) const { return CRadians(m_fValue + c.m_fValue); }
  CRadians operator-(const CRadians& c) const { return CRadians(m_fValue - c.m_fValue); }
  CRadians operator*(Real f) const { return CRadians(m_fValue * f); }
  friend CRadians operator*(Real f, const CRadians& c) { return CRadians(f * c.m_fValue); }
  CRadians operator/(Real f) const { return CRadians(m_fValue / f); }
  Real operator/(const CRadians& c) const { return m_fValue / c.m_fValue; }

  bool operator<(const CRadians& c) const { return m_fValue < c.m_fValue; }
  bool operator<=(const CRadians& c) const { return m_fValue <= c.m_fValue; }
  bool operator>(const CRadians& c) const { return m_fValue > c.m_fValue; }
  bool operator>=(const CRadians& c) const { return m_fValue >= c.m_fValue; }
  bool operator==(const CRadians& c) const { return m_fValue == c.m_fValue; }
  bool operator!=(const CRadians& c) const { return m_fValue != c.m_fValue; }

  friend std::ostream& operator<<(std::ostream& c_os, const CRadians& c) {
    return c_os << "CRadians(" << c.m_fValue << " -> " << c.m_fValue * 180.0 / ARGOS_PI << " degrees)";
  }
  friend std::istream& operator>>(std::istream& c_is, CRadians& c) { return c_is >> c.m_fValue; }

  static const CRadians PI, TWO_PI, PI_OVER_TWO, PI_OVER_THREE, PI_OVER_FOUR, PI_OVER_SIX, ZERO;
  static const CRange<CRadians> SIGNED_RANGE;    // [-pi, pi]
  static const CRange<CRadians> UNSIGNED_RANGE;  // [0, 2 pi]
  static constexpr Real RADIANS_TO_DEGREES = 180.0 / ARGOS_PI;

 private:
  Real m_fValue;
};

class CDegrees {
 public:
  constexpr CDegrees() : m_fValue(0.0) {}
  constexpr explicit CDegrees(Real f_value) : m_fValue(f_value) {}

  void FromValueInRadians(Real f_value) { m_fValue = f_value * 180.0 / ARGOS_PI; }
  Real GetValue() const { return m_fValue; }
  Real GetAbsoluteValue() const { return std::fabs(m_fValue); }
  void SetValue(Real f_value) { m_fValue = f_value; }

  // To [-180, 180).
  CDegrees& SignedNormalize() {
    m_fValue = std::fmod(m_fValue + 180.0, 360.0);
    if (m_fValue < 0.0) m_fValue += 360.0;
    m_fValue -= 180.0;
    return *this;
  }
  // To [0, 360).
  CDegrees& UnsignedNormalize() {
    m_fValue = std::fmod(m_fValue, 360.0);
    if (m_fValue < 0.0) m_fValue += 360.0;
    if (m_fValue >= 360.0) m_fValue = 0.0;
    return *this;
  }
  CDegrees& Negate() {
    m_fValue = -m_fValue;
    return *this;
  }

  CDegrees& operator+=(const CDegrees& c) { m_fValue += c.m_fValue; return *this; }
  CDegrees& operator-=(const CDegrees& c) { m_fValue -= c.m_fValue; return *this; }
  CDegrees& operator*=(Real f) { m_fValue *= f; return *this; }
  CDegrees& operator/=(Real f) { m_fValue /= f; return *this; }
  CDegrees operator+() const { return *this; }
  CDegrees operator-() const { return CDegrees(-m_fValue); }
  CDegrees operator+(const CDegrees& c) const { return CDegrees(m_fValue + c.m_fValue); }
  CDegrees operator-(const CDegrees& c) const { return CDegrees(m_fValue - c.m_fValue); }
  CDegrees operator*(Real f) const { return CDegrees(m_fValue * f); }
  friend CDegrees operator*(Real f, const CDegrees& c) { return CDegrees(f * c.m_fValue); }
  CDegrees operator/(Real f) const { return CDegrees(m_fValue / f); }
  Real operator/(const CDegrees& c) const { return m_fValue / c.m_fValue; }

  bool operator<(const CDegrees& c) const { return m_fValue < c.m_fValue; }
  bool operator<=(const CDegrees& c) const { return m_fValue <= c.m_fValue; }
  bool operator>(const CDegrees& c) const { return m_fValue > c.m_fValue; }
  bool operator>=(const CDegrees& c) const { return m_fValue >= c.m_fValue; }
  bool operator==(const CDegrees& c) const { return m_fValue == c.m_fValue; }
  bool operator!=(const CDegrees& c) const { return m_fValue != c.m_fValue; }

  friend std::ostream& operator<<(std::ostream& c_os, const CDegrees& c) {
    return c_os << "CDegrees(" << c.m_fValue << ")";
  }
  friend std::istream& operator>>(std::istream& c_is, CDegrees& c) { return c_is >> c.m_fValue; }

  static const CRange<CDegrees> SIGNED_RANGE;    // [-180, 180]
  static const CRange<CDegrees> UNSIGNED_RANGE;  // [0, 360]
  static constexpr Real DEGREES_TO_RADIANS = ARGOS_PI / 180.0;

 private:
  Real m_fValue;
};

inline const CRadians CRadians::PI(ARGOS_PI);
inline const CRadians CRadians::TWO_PI(2.0 * ARGOS_PI);
inline const CRadians CRadians::PI_OVER_TWO(ARGOS_PI / 2.0);
inline const CRadians CRadians::PI_OVER_THREE(ARGOS_PI / 3.0);
inline const CRadians CRadians::PI_OVER_FOUR(ARGOS_PI / 4.0);
inline const CRadians CRadians::PI_OVER_SIX(ARGOS_PI / 6.0);
inline const CRadians CRadians::ZERO(0.0);
inline const CRange<CRadians> CRadians::SIGNED_RANGE(CRadians(-ARGOS_PI), CRadians(ARGOS_PI));
inline const CRange<CRadians> CRadians::UNSIGNED_RANGE(CRadians(0.0), CRadians(2.0 * ARGOS_PI));
inline const CRange<CDegrees> CDegrees::SIGNED_RANGE(CDegrees(-180.0), CDegrees(180.0));
inline const CRange<CDegrees> CDegrees::UNSIGNED_RANGE(CDegrees(0.0), CDegrees(360.0));

inline CDegrees ToDegrees(const CRadians& c_radians) { return CDegrees(c_radians.GetValue() * 180.0 / ARGOS_PI); }
inline CRadians ToRadians(const CDegrees& c_degrees) { return CRadians(c_degrees.GetValue() * ARGOS_PI / 180.0); }

// c_angle1 - c_angle2, signed-normalised.
inline CRadians NormalizedDifference(const CRadians& c_angle1, const CRadians& c_angle2) {
  CRadians d = c_angle1 - c_angle2;
  return d.SignedNormalize();
}
inline CDegrees NormalizedDifference(const CDegrees& c_angle1, const CDegrees& c_angle2) {
  CDegrees d = c_angle1 - c_angle2;
  return d.SignedNormalize();
}

inline CRadians Abs(const CRadians& c) { return CRadians(std::fabs(c.GetValue())); }
inline CDegrees Abs(const CDegrees& c) { return CDegrees(std::fabs(c.GetValue())); }

inline void SinCos(const CRadians& c_radians, Real& f_sin, Real& f_cos) {
  f_sin = std::sin(c_radians.GetValue());
  f_cos = std::cos(c_radians.GetValue());
}
inline Real Sin(const CRadians& c_radians) { return std::sin(c_radians.GetValue()); }
inline Real Cos(const CRadians& c_radians) { return std::cos(c_radians.GetValue()); }
inline Real Tan(const CRadians& c_radians) { return std::tan(c_radians.GetValue()); }
inline CRadians ASin(Real f_value) { return CRadians(std::asin(f_value)); }
inline CRadians ACos(Real f_value) { return CRadians(std::acos(f_value)); }
inline CRadians ATan2(Real f_y, Real f_x) { return CRadians(std::atan2(f_y, f_x)); }

}  // namespace argos
