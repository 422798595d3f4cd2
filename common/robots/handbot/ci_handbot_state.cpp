#include "common/robots/handbot/ci_handbot_state.h"

namespace swarmanoid {

// The loops over the hand-bot table's devices, compiled once here.
template class RobotStateOf<HandBotDevices>;

CCI_HandBotState::~CCI_HandBotState() = default;

}  // namespace swarmanoid
