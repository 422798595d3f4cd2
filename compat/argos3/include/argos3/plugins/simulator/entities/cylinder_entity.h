#pragma once
// CCylinderEntity: a vertical cylinder of the arena. Radius and height in m.
#include <argos3/core/simulator/entity/composable_entity.h>
#include <argos3/core/simulator/entity/embodied_entity.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {

class CCylinderEntity : public CComposableEntity {
 public:
  CCylinderEntity(const std::string& str_id, const CVector3& c_position, const CQuaternion& c_orientation,
                  bool b_movable, Real f_radius, Real f_height, Real f_mass = 1.0);
  std::string GetTypeDescription() const override { return "cylinder"; }
  CEmbodiedEntity& GetEmbodiedEntity() { return m_cEmbodied; }
  const CEmbodiedEntity& GetEmbodiedEntity() const { return m_cEmbodied; }
  Real GetRadius() const { return m_fRadius; }
  Real GetHeight() const { return m_fHeight; }
  Real GetMass() const { return m_fMass; }
  const CVector3& GetInitPosition() const { return m_cInitPosition; }
  const CQuaternion& GetInitOrientation() const { return m_cInitOrientation; }

 private:
  CEmbodiedEntity m_cEmbodied;
  Real m_fRadius, m_fHeight, m_fMass;
  CVector3 m_cInitPosition;
  CQuaternion m_cInitOrientation;
};

}  // namespace argos
