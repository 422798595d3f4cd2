// The foot-bot's device interfaces: their out-of-line virtual destructors (which anchor each
// interface's type information in the common library, so dynamic_cast works across plugins)
// and the geometry of the proximity and light rings.
#include "common/robots/footbot/ci_footbot_base_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_beacon_actuator.h"
#include "common/robots/footbot/ci_footbot_distance_scanner_actuator.h"
#include "common/robots/footbot/ci_footbot_distance_scanner_sensor.h"
#include "common/robots/footbot/ci_footbot_gripper_actuator.h"
#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/robots/footbot/ci_footbot_turret_actuator.h"
#include "common/robots/footbot/ci_footbot_turret_torque_sensor.h"

namespace swarmanoid {

CCI_FootBotProximitySensor::CCI_FootBotProximitySensor() {
  // The same angles for every foot-bot: computed once (a reset makes thousands of these).
  static const auto angles = [] {
    std::array<math::Radians, kNumSensors> a;
    for (std::size_t i = 0; i < kNumSensors; ++i) a[i] = SensorAngle(i);
    return a;
  }();
  for (std::size_t i = 0; i < kNumSensors; ++i) readings_[i].angle = angles[i];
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

CCI_FootBotMotorGroundSensor::~CCI_FootBotMotorGroundSensor() = default;
CCI_FootBotBaseGroundSensor::~CCI_FootBotBaseGroundSensor() = default;

// Same layout as the proximity ring.
CCI_FootBotLightSensor::CCI_FootBotLightSensor() {
  for (std::size_t i = 0; i < kNumSensors; ++i)
    readings_[i].angle = CCI_FootBotProximitySensor::SensorAngle(i, kNumSensors);
}
CCI_FootBotLightSensor::~CCI_FootBotLightSensor() = default;

CCI_FootBotDistanceScannerSensor::~CCI_FootBotDistanceScannerSensor() = default;
CCI_FootBotDistanceScannerActuator::~CCI_FootBotDistanceScannerActuator() = default;
CCI_FootBotGripperActuator::~CCI_FootBotGripperActuator() = default;
CCI_FootBotGripperSensor::~CCI_FootBotGripperSensor() = default;
CCI_FootBotTurretActuator::~CCI_FootBotTurretActuator() = default;
CCI_FootBotTurretEncoderSensor::~CCI_FootBotTurretEncoderSensor() = default;
CCI_FootBotTurretTorqueSensor::~CCI_FootBotTurretTorqueSensor() = default;
CCI_FootBotBeaconActuator::~CCI_FootBotBeaconActuator() = default;

}  // namespace swarmanoid
