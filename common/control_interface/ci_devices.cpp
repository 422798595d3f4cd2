// Out-of-line virtual destructors of the device interfaces several robots share: they anchor
// each interface's type information in the common library, so dynamic_cast works across
// plugins. (A robot's own devices: common/robots/<robot>/<robot>_devices.cpp.)
#include <string>

#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/utility/errors.h"

namespace swarmanoid {

CCI_DifferentialSteeringActuator::~CCI_DifferentialSteeringActuator() = default;
CCI_DifferentialSteeringSensor::~CCI_DifferentialSteeringSensor() = default;

CCI_LEDsActuator::~CCI_LEDsActuator() = default;
void CCI_LEDsActuator::SetSingleColor(std::size_t index, Color color) {
  if (index >= colors_.size())
    throw InputError("LED index " + std::to_string(index) + " out of range (the ring has " +
                     std::to_string(colors_.size()) + " LEDs)");
  colors_[index] = color;
}

CCI_ColoredBlobOmnidirectionalCameraSensor::~CCI_ColoredBlobOmnidirectionalCameraSensor() = default;
CCI_ColoredBlobPerspectiveCameraSensor::~CCI_ColoredBlobPerspectiveCameraSensor() = default;

CCI_RangeAndBearingSensor::~CCI_RangeAndBearingSensor() = default;
CCI_RangeAndBearingActuator::~CCI_RangeAndBearingActuator() = default;
void CCI_RangeAndBearingActuator::SetData(std::size_t index, std::uint8_t value) {
  if (index >= data_.size())
    throw InputError("range-and-bearing payload byte " + std::to_string(index) +
                     " out of range (the payload has " + std::to_string(data_.size()) +
                     " bytes)");
  data_[index] = value;
}

CCI_BatterySensor::~CCI_BatterySensor() = default;
CCI_PositioningSensor::~CCI_PositioningSensor() = default;

}  // namespace swarmanoid
