#include "compat/argos3/robot_link.h"

namespace argos::compat {

CRobotLink::~CRobotLink() = default;

}  // namespace argos::compat
