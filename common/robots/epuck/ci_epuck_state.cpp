#include "common/robots/epuck/ci_epuck_state.h"

namespace swarmanoid {

// The loops over the e-puck table's devices, compiled once here.
template class RobotStateOf<EPuckDevices>;

CCI_EPuckState::~CCI_EPuckState() = default;

}  // namespace swarmanoid
