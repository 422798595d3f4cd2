#include "common/robots/eyebot/ci_eyebot_state.h"

namespace swarmanoid {

// The loops over the eye-bot table's devices, compiled once here.
template class RobotStateOf<EyeBotDevices>;

CCI_EyeBotState::~CCI_EyeBotState() = default;

}  // namespace swarmanoid
