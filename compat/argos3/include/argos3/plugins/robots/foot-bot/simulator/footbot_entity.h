#pragma once
// CFootBotEntity: a foot-bot of the arena. Loop functions reach its body (position,
// orientation) and its controller; one made with new is built by AddEntity.
#include <argos3/core/simulator/entity/composable_entity.h>
#include <argos3/core/simulator/entity/controllable_entity.h>
#include <argos3/core/simulator/entity/embodied_entity.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {

class CRobotEntity : public CComposableEntity {
 public:
  CRobotEntity(const std::string& str_type, const std::string& str_id, const std::string& str_controller_id,
               const CVector3& c_position, const CQuaternion& c_orientation);
  std::string GetTypeDescription() const override { return m_strType; }
  CEmbodiedEntity& GetEmbodiedEntity() { return m_cEmbodied; }
  const CEmbodiedEntity& GetEmbodiedEntity() const { return m_cEmbodied; }
  CControllableEntity& GetControllableEntity() { return m_cControllable; }
  const CControllableEntity& GetControllableEntity() const { return m_cControllable; }
  // Where AddEntity builds it.
  const CVector3& GetInitPosition() const { return m_cInitPosition; }
  const CQuaternion& GetInitOrientation() const { return m_cInitOrientation; }

 protected:
  // The entity's XML attributes beyond id, for AddEntity (rab_range...).
  std::vector<std::pair<std::string, std::string>> m_vecAttributes;

 private:
  friend class compat::CSession;
  std::string m_strType;
  CVector3 m_cInitPosition;
  CQuaternion m_cInitOrientation;
  CEmbodiedEntity m_cEmbodied;
  CControllableEntity m_cControllable;

 public:
  const std::vector<std::pair<std::string, std::string>>& GetAttributes() const { return m_vecAttributes; }
};

class CFootBotEntity : public CRobotEntity {
 public:
  CFootBotEntity(const std::string& str_id, const std::string& str_controller_id,
                 const CVector3& c_position = CVector3(), const CQuaternion& c_orientation = CQuaternion(),
                 Real f_rab_range = 3.0, size_t un_rab_data_size = 10, const std::string& str_bat_model = "",
                 const CRadians& c_omnicam_aperture = ToRadians(CDegrees(70.0)), bool b_perspcam_front = true,
                 const CRadians& c_perspcam_aperture = ToRadians(CDegrees(30.0)), Real f_perspcam_focal_length = 0.035,
                 Real f_perspcam_range = 2.0);
};

}  // namespace argos
