#pragma once
// CVector2: a 2D vector (x, y) with ARGoS3's operations; written and read as "x,y".
#include <array>
#include <cmath>
#include <istream>
#include <ostream>

#include <argos3/core/utility/datatypes/datatypes.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/general.h>
#include <argos3/core/utility/string_utilities.h>

namespace argos {

class CVector2 {
 public:
  static const CVector2 X, Y, ZERO;

  constexpr CVector2() : m_fX(0.0), m_fY(0.0) {}
  constexpr CVector2(Real f_x, Real f_y) : m_fX(f_x), m_fY(f_y) {}
  explicit CVector2(const std::array<Real, 2>& arr_coordinates) : m_fX(arr_coordinates[0]), m_fY(arr_coordinates[1]) {}
  // Polar: length and angle (CCW from x).
  CVector2(Real f_length, const CRadians& c_angle)
      : m_fX(Cos(c_angle) * f_length), m_fY(Sin(c_angle) * f_length) {}

  Real GetX() const { return m_fX; }
  void SetX(Real f_x) { m_fX = f_x; }
  Real GetY() const { return m_fY; }
  void SetY(Real f_y) { m_fY = f_y; }
  void Set(Real f_x, Real f_y) {
    m_fX = f_x;
    m_fY = f_y;
  }
  void Set(const std::array<Real, 2>& arr_coordinates) { Set(arr_coordinates[0], arr_coordinates[1]); }
  void FromPolarCoordinates(Real f_length, const CRadians& c_angle) {
    m_fX = Cos(c_angle) * f_length;
    m_fY = Sin(c_angle) * f_length;
  }

  Real SquareLength() const { return m_fX * m_fX + m_fY * m_fY; }
  Real Length() const { return std::sqrt(SquareLength()); }
  CRadians Angle() const { return ATan2(m_fY, m_fX); }
  CVector2& Normalize() {
    const Real l = Length();
    m_fX /= l;
    m_fY /= l;
    return *this;
  }
  // Counter-clockwise by c_angle.
  CVector2& Rotate(const CRadians& c_angle) {
    Real s, c;
    SinCos(c_angle, s, c);
    const Real x = m_fX * c - m_fY * s;
    m_fY = m_fX * s + m_fY * c;
    m_fX = x;
    return *this;
  }
  Real DotProduct(const CVector2& c) const { return m_fX * c.m_fX + m_fY * c.m_fY; }
  // The z component of the 3D cross product.
  Real CrossProduct(const CVector2& c) const { return m_fX * c.m_fY - m_fY * c.m_fX; }
  CVector2& Scale(Real f_scale_x, Real f_scale_y) {
    m_fX *= f_scale_x;
    m_fY *= f_scale_y;
    return *this;
  }
  // Turned by +90 degrees.
  CVector2& Perpendicularize() {
    const Real x = m_fX;
    m_fX = -m_fY;
    m_fY = x;
    return *this;
  }
  CVector2& Absolute() {
    m_fX = std::fabs(m_fX);
    m_fY = std::fabs(m_fY);
    return *this;
  }

  bool operator==(const CVector2& c) const { return m_fX == c.m_fX && m_fY == c.m_fY; }
  bool operator!=(const CVector2& c) const { return !(*this == c); }
  // Lexicographic, for ordered containers.
  bool operator<(const CVector2& c) const { return m_fX < c.m_fX || (m_fX == c.m_fX && m_fY < c.m_fY); }
  CVector2& operator+=(const CVector2& c) { m_fX += c.m_fX; m_fY += c.m_fY; return *this; }
  CVector2& operator-=(const CVector2& c) { m_fX -= c.m_fX; m_fY -= c.m_fY; return *this; }
  CVector2& operator*=(Real f) { m_fX *= f; m_fY *= f; return *this; }
  CVector2& operator/=(Real f) { m_fX /= f; m_fY /= f; return *this; }
  CVector2 operator+(const CVector2& c) const { return CVector2(m_fX + c.m_fX, m_fY + c.m_fY); }
  CVector2 operator-(const CVector2& c) const { return CVector2(m_fX - c.m_fX, m_fY - c.m_fY); }
  CVector2 operator*(Real f) const { return CVector2(m_fX * f, m_fY * f); }
  CVector2 operator/(Real f) const { return CVector2(m_fX / f, m_fY / f); }
  CVector2 operator-() const { return CVector2(-m_fX, -m_fY); }
  friend CVector2 operator*(Real f, const CVector2& c) { return CVector2(f * c.m_fX, f * c.m_fY); }

  friend std::ostream& operator<<(std::ostream& c_os, const CVector2& c) { return c_os << c.m_fX << "," << c.m_fY; }
  friend std::istream& operator>>(std::istream& c_is, CVector2& c) {
    Real values[2];
    ParseValues<Real>(c_is, 2, values, ',');
    c.Set(values[0], values[1]);
    return c_is;
  }

 private:
  Real m_fX, m_fY;
};

inline const CVector2 CVector2::X(1.0, 0.0);
inline const CVector2 CVector2::Y(0.0, 1.0);
inline const CVector2 CVector2::ZERO(0.0, 0.0);

inline Real SquareDistance(const CVector2& c_v1, const CVector2& c_v2) { return (c_v1 - c_v2).SquareLength(); }
inline Real Distance(const CVector2& c_v1, const CVector2& c_v2) { return (c_v1 - c_v2).Length(); }

}  // namespace argos
