#include "common/robots/footbot/ci_footbot_state.h"

namespace swarmanoid {

// The loops over the foot-bot table's devices, compiled once here.
template class RobotStateOf<FootBotDevices>;

CCI_FootBotState::~CCI_FootBotState() = default;

}  // namespace swarmanoid
