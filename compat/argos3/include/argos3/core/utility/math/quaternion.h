#pragma once
// CQuaternion: a rotation (w, x, y, z). Euler angles in ARGoS3's order: z (yaw), y (pitch),
// x (roll), applied as R = Rz * Ry * Rx. Read from text as "z,y,x" in degrees, as ARGoS3
// reads orientations.
#include <cmath>
#include <istream>
#include <ostream>

#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {

class CQuaternion {
 public:
  CQuaternion() : m_fW(1.0), m_fX(0.0), m_fY(0.0), m_fZ(0.0) {}
  CQuaternion(Real f_real, Real f_img1, Real f_img2, Real f_img3)
      : m_fW(f_real), m_fX(f_img1), m_fY(f_img2), m_fZ(f_img3) {}
  CQuaternion(const CRadians& c_angle, const CVector3& c_axis) { FromAngleAxis(c_angle, c_axis); }

  Real GetW() const { return m_fW; }
  Real GetX() const { return m_fX; }
  Real GetY() const { return m_fY; }
  Real GetZ() const { return m_fZ; }
  void SetW(Real f) { m_fW = f; }
  void SetX(Real f) { m_fX = f; }
  void SetY(Real f) { m_fY = f; }
  void SetZ(Real f) { m_fZ = f; }
  void Set(Real f_w, Real f_x, Real f_y, Real f_z) {
    m_fW = f_w;
    m_fX = f_x;
    m_fY = f_y;
    m_fZ = f_z;
  }

  CQuaternion Conjugate() const { return CQuaternion(m_fW, -m_fX, -m_fY, -m_fZ); }
  CQuaternion Inverse() const {
    const Real n = SquareLength();
    return CQuaternion(m_fW / n, -m_fX / n, -m_fY / n, -m_fZ / n);
  }
  Real SquareLength() const { return m_fW * m_fW + m_fX * m_fX + m_fY * m_fY + m_fZ * m_fZ; }
  Real Length() const { return std::sqrt(SquareLength()); }
  CQuaternion& Normalize() {
    const Real l = Length();
    m_fW /= l;
    m_fX /= l;
    m_fY /= l;
    m_fZ /= l;
    return *this;
  }

  // A rotation of c_angle about c_axis (normalised here).
  CQuaternion& FromAngleAxis(const CRadians& c_angle, const CVector3& c_axis) {
    const Real l = c_axis.Length();
    Real s, c;
    SinCos(c_angle * 0.5, s, c);
    if (l <= 0) {
      Set(1, 0, 0, 0);
    } else {
      m_fW = c;
      m_fX = c_axis.GetX() / l * s;
      m_fY = c_axis.GetY() / l * s;
      m_fZ = c_axis.GetZ() / l * s;
    }
    return *this;
  }
  void ToAngleAxis(CRadians& c_angle, CVector3& c_axis) const {
    const Real sq = m_fX * m_fX + m_fY * m_fY + m_fZ * m_fZ;
    if (sq > 0) {
      c_angle = CRadians(2.0 * std::acos(std::fmax(-1.0, std::fmin(1.0, m_fW))));
      const Real inv = 1.0 / std::sqrt(sq);
      c_axis.Set(m_fX * inv, m_fY * inv, m_fZ * inv);
    } else {
      c_angle = CRadians::ZERO;
      c_axis = CVector3::X;
    }
  }
  CQuaternion& FromEulerAngles(const CRadians& c_z_angle, const CRadians& c_y_angle, const CRadians& c_x_angle) {
    Real sz, cz, sy, cy, sx, cx;
    SinCos(c_z_angle * 0.5, sz, cz);
    SinCos(c_y_angle * 0.5, sy, cy);
    SinCos(c_x_angle * 0.5, sx, cx);
    m_fW = cz * cy * cx + sz * sy * sx;
    m_fX = cz * cy * sx - sz * sy * cx;
    m_fY = cz * sy * cx + sz * cy * sx;
    m_fZ = sz * cy * cx - cz * sy * sx;
    return *this;
  }
  void ToEulerAngles(CRadians& c_z_angle, CRadians& c_y_angle, CRadians& c_x_angle) const {
    c_z_angle = CRadians(std::atan2(2.0 * (m_fW * m_fZ + m_fX * m_fY), 1.0 - 2.0 * (m_fY * m_fY + m_fZ * m_fZ)));
    c_y_angle = CRadians(std::asin(std::fmax(-1.0, std::fmin(1.0, 2.0 * (m_fW * m_fY - m_fZ * m_fX)))));
    c_x_angle = CRadians(std::atan2(2.0 * (m_fW * m_fX + m_fY * m_fZ), 1.0 - 2.0 * (m_fX * m_fX + m_fY * m_fY)));
  }
  // The rotation taking the direction of c_vector1 onto that of c_vector2.
  CQuaternion& BetweenTwoVectors(const CVector3& c_vector1, const CVector3& c_vector2) {
    CVector3 a = c_vector1, b = c_vector2;
    a.Normalize();
    b.Normalize();
    const Real d = a.DotProduct(b);
    CVector3 axis = a;
    axis.CrossProduct(b);
    if (d < -0.999999) {
      axis = CVector3::X;
      axis.CrossProduct(a);
      if (axis.Length() < 1e-6) {
        axis = CVector3::Y;
        axis.CrossProduct(a);
      }
      return FromAngleAxis(CRadians::PI, axis);
    }
    Set(1.0 + d, axis.GetX(), axis.GetY(), axis.GetZ());
    return Normalize();
  }

  CQuaternion operator*(const CQuaternion& q) const {
    return CQuaternion(m_fW * q.m_fW - m_fX * q.m_fX - m_fY * q.m_fY - m_fZ * q.m_fZ,
                       m_fW * q.m_fX + m_fX * q.m_fW + m_fY * q.m_fZ - m_fZ * q.m_fY,
                       m_fW * q.m_fY - m_fX * q.m_fZ + m_fY * q.m_fW + m_fZ * q.m_fX,
                       m_fW * q.m_fZ + m_fX * q.m_fY - m_fY * q.m_fX + m_fZ * q.m_fW);
  }
  CQuaternion& operator*=(const CQuaternion& q) { return *this = *this * q; }
  CQuaternion operator+(const CQuaternion& q) const {
    return CQuaternion(m_fW + q.m_fW, m_fX + q.m_fX, m_fY + q.m_fY, m_fZ + q.m_fZ);
  }
  CQuaternion operator-(const CQuaternion& q) const {
    return CQuaternion(m_fW - q.m_fW, m_fX - q.m_fX, m_fY - q.m_fY, m_fZ - q.m_fZ);
  }
  bool operator==(const CQuaternion& q) const {
    return m_fW == q.m_fW && m_fX == q.m_fX && m_fY == q.m_fY && m_fZ == q.m_fZ;
  }
  bool operator!=(const CQuaternion& q) const { return !(*this == q); }

  friend std::ostream& operator<<(std::ostream& c_os, const CQuaternion& q) {
    return c_os << q.m_fW << "," << q.m_fX << "," << q.m_fY << "," << q.m_fZ;
  }
  friend std::istream& operator>>(std::istream& c_is, CQuaternion& q) {
    Real degrees[3];
    ParseValues<Real>(c_is, 3, degrees, ',');
    q.FromEulerAngles(ToRadians(CDegrees(degrees[0])), ToRadians(CDegrees(degrees[1])),
                      ToRadians(CDegrees(degrees[2])));
    return c_is;
  }

 private:
  Real m_fW, m_fX, m_fY, m_fZ;
};

inline CVector3& CVector3::Rotate(const CQuaternion& c_quaternion) {
  const CQuaternion p(0.0, m_fX, m_fY, m_fZ);
  const CQuaternion r = c_quaternion * p * c_quaternion.Inverse();
  Set(r.GetX(), r.GetY(), r.GetZ());
  return *this;
}

}  // namespace argos
