// Out-of-line virtual destructors: they anchor each interface's type information in the common
// library, so dynamic_cast works across plugin boundaries.
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_footbot_proximity_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"

namespace swarmanoid {

CCI_DifferentialSteeringActuator::~CCI_DifferentialSteeringActuator() = default;

CCI_LEDsActuator::~CCI_LEDsActuator() = default;
void CCI_LEDsActuator::SetSingleColor(std::size_t index, Color color) {
  if (index >= colors_.size())
    throw InputError("LED index " + std::to_string(index) + " out of range (the ring has " +
                     std::to_string(colors_.size()) + " LEDs)");
  colors_[index] = color;
}

CCI_FootBotProximitySensor::CCI_FootBotProximitySensor() {
  for (std::size_t i = 0; i < kNumSensors; ++i) readings_[i].angle = SensorAngle(i);
}
CCI_FootBotProximitySensor::~CCI_FootBotProximitySensor() = default;

const std::array<math::Vector2, CCI_FootBotProximitySensor::kNumSensors>&
CCI_FootBotProximitySensor::Directions() {
  static const auto directions = [] {
    std::array<math::Vector2, kNumSensors> d;
    for (std::size_t i = 0; i < kNumSensors; ++i) d[i] = math::FromPolar(1.0, SensorAngle(i));
    return d;
  }();
  return directions;
}

math::Radians CCI_FootBotProximitySensor::SensorAngle(std::size_t index, std::size_t count) {
  return math::Radians((static_cast<double>(index) + 0.5) * math::kTwoPi /
                       static_cast<double>(count))
      .SignedNormalized();
}

}  // namespace swarmanoid
