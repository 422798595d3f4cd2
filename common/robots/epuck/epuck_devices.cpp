// The e-puck's device interfaces: their out-of-line virtual destructors (which anchor each
// interface's type information in the common library, so dynamic_cast works across plugins)
// and the layout of the proximity ring and the ground sensors.
#include "common/robots/epuck/ci_epuck_ground_sensor.h"
#include "common/robots/epuck/ci_epuck_proximity_sensor.h"

namespace swarmanoid {

namespace {
// IR0 ... IR7, degrees CCW from the front (ci_epuck_proximity_sensor.h).
constexpr double kSensorDegrees[CCI_EPuckProximitySensor::kNumSensors] = {-15, -45, -90, -150, 150, 90, 45, 15};
}  // namespace

math::Radians CCI_EPuckProximitySensor::SensorAngle(std::size_t index) {
  return math::Radians(math::Degrees(kSensorDegrees[index]));
}

CCI_EPuckProximitySensor::CCI_EPuckProximitySensor() {
  for (std::size_t i = 0; i < kNumSensors; ++i) readings_[i].angle = SensorAngle(i);
}
CCI_EPuckProximitySensor::~CCI_EPuckProximitySensor() = default;

const std::array<math::Vector2, CCI_EPuckProximitySensor::kNumSensors>& CCI_EPuckProximitySensor::Directions() {
  static const auto directions = [] {
    std::array<math::Vector2, kNumSensors> d;
    for (std::size_t i = 0; i < kNumSensors; ++i) d[i] = math::FromPolar(1.0, SensorAngle(i));
    return d;
  }();
  return directions;
}

CCI_EPuckGroundSensor::CCI_EPuckGroundSensor() {
  for (std::size_t i = 0; i < kNumSensors; ++i)
    readings_[i].offset_m = math::Vector2(kOffsetX, kSpacing * (1.0 - static_cast<double>(i)));
}
CCI_EPuckGroundSensor::~CCI_EPuckGroundSensor() = default;

}  // namespace swarmanoid
