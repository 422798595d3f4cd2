#pragma once
// CBoxEntity: a box of the arena (a wall, an obstacle, an object to push). Size in m.
#include <argos3/core/simulator/entity/composable_entity.h>
#include <argos3/core/simulator/entity/embodied_entity.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {

class CBoxEntity : public CComposableEntity {
 public:
  CBoxEntity(const std::string& str_id, const CVector3& c_position, const CQuaternion& c_orientation, bool b_movable,
             const CVector3& c_size, Real f_mass = 1.0);
  std::string GetTypeDescription() const override { return "box"; }
  CEmbodiedEntity& GetEmbodiedEntity() { return m_cEmbodied; }
  const CEmbodiedEntity& GetEmbodiedEntity() const { return m_cEmbodied; }
  const CVector3& GetSize() const { return m_cSize; }
  Real GetMass() const { return m_fMass; }
  const CVector3& GetInitPosition() const { return m_cInitPosition; }
  const CQuaternion& GetInitOrientation() const { return m_cInitOrientation; }

 private:
  CEmbodiedEntity m_cEmbodied;
  CVector3 m_cSize;
  Real m_fMass;
  CVector3 m_cInitPosition;
  CQuaternion m_cInitOrientation;
};

}  // namespace argos
