// Out-of-line virtual destructors of the foot-bot's and the shared device interfaces: they anchor
// each interface's type information in the common library, so dynamic_cast works across plugins.
#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/control_interface/ci_footbot_base_ground_sensor.h"
#include "common/control_interface/ci_footbot_beacon_actuator.h"
#include "common/control_interface/ci_footbot_distance_scanner_actuator.h"
#include "common/control_interface/ci_footbot_distance_scanner_sensor.h"
#include "common/control_interface/ci_footbot_gripper_actuator.h"
#include "common/control_interface/ci_footbot_light_sensor.h"
#include "common/control_interface/ci_footbot_motor_ground_sensor.h"
#include "common/control_interface/ci_footbot_proximity_sensor.h"
#include "common/control_interface/ci_footbot_turret_actuator.h"
#include "common/control_interface/ci_footbot_turret_torque_sensor.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"

#include <string>

#include "common/utility/errors.h"

namespace swarmanoid {

CCI_FootBotMotorGroundSensor::~CCI_FootBotMotorGroundSensor() = default;
CCI_FootBotBaseGroundSensor::~CCI_FootBotBaseGroundSensor() = default;

// Same layout as the proximity ring.
CCI_FootBotLightSensor::CCI_FootBotLightSensor() {
  for (std::size_t i = 0; i < kNumSensors; ++i)
    readings_[i].angle = CCI_FootBotProximitySensor::SensorAngle(i, kNumSensors);
}
CCI_FootBotLightSensor::~CCI_FootBotLightSensor() = default;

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

CCI_FootBotDistanceScannerSensor::~CCI_FootBotDistanceScannerSensor() = default;
CCI_FootBotDistanceScannerActuator::~CCI_FootBotDistanceScannerActuator() = default;
CCI_FootBotGripperActuator::~CCI_FootBotGripperActuator() = default;
CCI_FootBotGripperSensor::~CCI_FootBotGripperSensor() = default;
CCI_FootBotTurretActuator::~CCI_FootBotTurretActuator() = default;
CCI_FootBotTurretEncoderSensor::~CCI_FootBotTurretEncoderSensor() = default;
CCI_FootBotTurretTorqueSensor::~CCI_FootBotTurretTorqueSensor() = default;
CCI_DifferentialSteeringSensor::~CCI_DifferentialSteeringSensor() = default;
CCI_BatterySensor::~CCI_BatterySensor() = default;
CCI_PositioningSensor::~CCI_PositioningSensor() = default;
CCI_FootBotBeaconActuator::~CCI_FootBotBeaconActuator() = default;

}  // namespace swarmanoid
