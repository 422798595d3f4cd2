#pragma once
// CEPuckEntity: an e-puck of the arena (its body and its controller).
#include <argos3/plugins/robots/foot-bot/simulator/footbot_entity.h>

namespace argos {

class CEPuckEntity : public CRobotEntity {
 public:
  CEPuckEntity(const std::string& str_id, const std::string& str_controller_id,
               const CVector3& c_position = CVector3(), const CQuaternion& c_orientation = CQuaternion(),
               Real f_rab_range = 0.8, size_t un_rab_data_size = 2);
};

}  // namespace argos
