#pragma once
// CPositionalEntity: an entity with a pose but no body (a light). Its position and
// orientation are the swarmanoid entity's.
#include <argos3/core/simulator/entity/entity.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {

class CPositionalEntity : public CEntity {
 public:
  CPositionalEntity(CComposableEntity* pc_parent, const std::string& str_id) : CEntity(pc_parent, str_id) {}
  std::string GetTypeDescription() const override { return "position"; }
  // m, arena frame.
  const CVector3& GetPosition() const;
  const CQuaternion& GetOrientation() const;
  // Moves it between ticks (no collisions: it has no body).
  void SetPosition(const CVector3& c_position);
  void SetOrientation(const CQuaternion& c_orientation);
  void MoveTo(const CVector3& c_position, const CQuaternion& c_orientation) {
    SetPosition(c_position);
    SetOrientation(c_orientation);
  }

 protected:
  // Set before AddEntity: where to build it.
  CVector3 m_cInitPosition;
  CQuaternion m_cInitOrientation;

 private:
  mutable CVector3 m_cPosition;
  mutable CQuaternion m_cOrientation;
};

}  // namespace argos
