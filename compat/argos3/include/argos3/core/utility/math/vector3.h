#pragma once
// CVector3: a 3D vector (x, y, z) with ARGoS3's operations; written and read as "x,y,z".
#include <cmath>
#include <istream>
#include <ostream>

#include <argos3/core/utility/datatypes/datatypes.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector2.h>

namespace argos {

class CQuaternion;

class CVector3 {
 public:
  static const CVector3 X, Y, Z, ZERO;

  constexpr CVector3() : m_fX(0.0), m_fY(0.0), m_fZ(0.0) {}
  constexpr CVector3(Real f_x, Real f_y, Real f_z) : m_fX(f_x), m_fY(f_y), m_fZ(f_z) {}
  // Spherical: length, inclination (from +z) and azimuth (CCW from +x).
  CVector3(Real f_radius, const CRadians& c_inclination, const CRadians& c_azimuth) {
    FromSphericalCoords(f_radius, c_inclination, c_azimuth);
  }

  Real GetX() const { return m_fX; }
  void SetX(Real f_x) { m_fX = f_x; }
  Real GetY() const { return m_fY; }
  void SetY(Real f_y) { m_fY = f_y; }
  Real GetZ() const { return m_fZ; }
  void SetZ(Real f_z) { m_fZ = f_z; }
  void Set(Real f_x, Real f_y, Real f_z) {
    m_fX = f_x;
    m_fY = f_y;
    m_fZ = f_z;
  }
  CVector3& FromSphericalCoords(Real f_radius, const CRadians& c_inclination, const CRadians& c_azimuth) {
    Real si, ci, sa, ca;
    SinCos(c_inclination, si, ci);
    SinCos(c_azimuth, sa, ca);
    Set(f_radius * si * ca, f_radius * si * sa, f_radius * ci);
    return *this;
  }
  void ToSphericalCoords(Real& f_radius, CRadians& c_inclination, CRadians& c_azimuth) const {
    f_radius = Length();
    c_inclination = f_radius > 0 ? ACos(m_fZ / f_radius) : CRadians::ZERO;
    c_azimuth = ATan2(m_fY, m_fX);
  }

  Real SquareLength() const { return m_fX * m_fX + m_fY * m_fY + m_fZ * m_fZ; }
  Real Length() const { return std::sqrt(SquareLength()); }
  CVector3& Normalize() {
    const Real l = Length();
    m_fX /= l;
    m_fY /= l;
    m_fZ /= l;
    return *this;
  }
  // Counter-clockwise about each axis (right-handed).
  CVector3& RotateX(const CRadians& c_angle) {
    Real s, c;
    SinCos(c_angle, s, c);
    const Real y = m_fY * c - m_fZ * s;
    m_fZ = m_fY * s + m_fZ * c;
    m_fY = y;
    return *this;
  }
  CVector3& RotateY(const CRadians& c_angle) {
    Real s, c;
    SinCos(c_angle, s, c);
    const Real x = m_fX * c + m_fZ * s;
    m_fZ = -m_fX * s + m_fZ * c;
    m_fX = x;
    return *this;
  }
  CVector3& RotateZ(const CRadians& c_angle) {
    Real s, c;
    SinCos(c_angle, s, c);
    const Real x = m_fX * c - m_fY * s;
    m_fY = m_fX * s + m_fY * c;
    m_fX = x;
    return *this;
  }
  // By a rotation quaternion (defined in quaternion.h).
  CVector3& Rotate(const CQuaternion& c_quaternion);

  CRadians GetXAngle() const { return ATan2(m_fZ, m_fY); }
  CRadians GetYAngle() const { return ATan2(m_fX, m_fZ); }
  CRadians GetZAngle() const { return ATan2(m_fY, m_fX); }

  Real DotProduct(const CVector3& c) const { return m_fX * c.m_fX + m_fY * c.m_fY + m_fZ * c.m_fZ; }
  CVector3& CrossProduct(const CVector3& c) {
    const Real x = m_fY * c.m_fZ - m_fZ * c.m_fY;
    const Real y = m_fZ * c.m_fX - m_fX * c.m_fZ;
    const Real z = m_fX * c.m_fY - m_fY * c.m_fX;
    Set(x, y, z);
    return *this;
  }
  CVector2& ProjectOntoXY(CVector2& c_proj) const {
    c_proj.Set(m_fX, m_fY);
    return c_proj;
  }
  CVector2& ProjectOntoYZ(CVector2& c_proj) const {
    c_proj.Set(m_fY, m_fZ);
    return c_proj;
  }
  CVector2& ProjectOntoXZ(CVector2& c_proj) const {
    c_proj.Set(m_fX, m_fZ);
    return c_proj;
  }
  CVector3& Negate() {
    m_fX = -m_fX;
    m_fY = -m_fY;
    m_fZ = -m_fZ;
    return *this;
  }

  bool operator==(const CVector3& c) const { return m_fX == c.m_fX && m_fY == c.m_fY && m_fZ == c.m_fZ; }
  bool operator!=(const CVector3& c) const { return !(*this == c); }
  bool operator<(const CVector3& c) const {
    if (m_fX != c.m_fX) return m_fX < c.m_fX;
    if (m_fY != c.m_fY) return m_fY < c.m_fY;
    return m_fZ < c.m_fZ;
  }
  CVector3& operator+=(const CVector3& c) { m_fX += c.m_fX; m_fY += c.m_fY; m_fZ += c.m_fZ; return *this; }
  CVector3& operator-=(const CVector3& c) { m_fX -= c.m_fX; m_fY -= c.m_fY; m_fZ -= c.m_fZ; return *this; }
  CVector3& operator*=(Real f) { m_fX *= f; m_fY *= f; m_fZ *= f; return *this; }
  CVector3& operator/=(Real f) { m_fX /= f; m_fY /= f; m_fZ /= f; return *this; }
  CVector3 operator+(const CVector3& c) const { return CVector3(m_fX + c.m_fX, m_fY + c.m_fY, m_fZ + c.m_fZ); }
  CVector3 operator-(const CVector3& c) const { return CVector3(m_fX - c.m_fX, m_fY - c.m_fY, m_fZ - c.m_fZ); }
  CVector3 operator*(Real f) const { return CVector3(m_fX * f, m_fY * f, m_fZ * f); }
  CVector3 operator/(Real f) const { return CVector3(m_fX / f, m_fY / f, m_fZ / f); }
  CVector3 operator-() const { return CVector3(-m_fX, -m_fY, -m_fZ); }
  friend CVector3 operator*(Real f, const CVector3& c) { return c * f; }

  friend std::ostream& operator<<(std::ostream& c_os, const CVector3& c) {
    return c_os << c.m_fX << "," << c.m_fY << "," << c.m_fZ;
  }
  friend std::istream& operator>>(std::istream& c_is, CVector3& c) {
    Real values[3];
    ParseValues<Real>(c_is, 3, values, ',');
    c.Set(values[0], values[1], values[2]);
    return c_is;
  }

 private:
  Real m_fX, m_fY, m_fZ;
};

inline const CVector3 CVector3::X(1.0, 0.0, 0.0);
inline const CVector3 CVector3::Y(0.0, 1.0, 0.0);
inline const CVector3 CVector3::Z(0.0, 0.0, 1.0);
inline const CVector3 CVector3::ZERO(0.0, 0.0, 0.0);

inline Real SquareDistance(const CVector3& c_v1, const CVector3& c_v2) { return (c_v1 - c_v2).SquareLength(); }
inline Real Distance(const CVector3& c_v1, const CVector3& c_v2) { return (c_v1 - c_v2).Length(); }

}  // namespace argos

#include <argos3/core/utility/math/quaternion.h>
