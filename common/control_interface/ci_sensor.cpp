#include "common/control_interface/ci_sensor.h"

namespace swarmanoid {

CCI_Sensor::~CCI_Sensor() = default;
void CCI_Sensor::Init(const ConfigNode&) {}
CCI_Actuator::~CCI_Actuator() = default;
void CCI_Actuator::Init(const ConfigNode&) {}

}  // namespace swarmanoid
