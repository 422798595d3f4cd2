#pragma once
// CEyeBotEntity: an eye-bot of the arena (its body and its controller).
#include <argos3/plugins/robots/foot-bot/simulator/footbot_entity.h>

namespace argos {

class CEyeBotEntity : public CRobotEntity {
 public:
  CEyeBotEntity(const std::string& str_id, const std::string& str_controller_id,
                const CVector3& c_position = CVector3(), const CQuaternion& c_orientation = CQuaternion(),
                Real f_rab_range = 3.0, size_t un_rab_data_size = 10);
};

}  // namespace argos
