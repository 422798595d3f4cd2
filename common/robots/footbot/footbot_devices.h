#pragma once
// The foot-bot's devices: one row each (common/control_interface/device_table.h):
// (id in CCI_FootBotState::Device, XML element, CCI interface, name in code).
#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/control_interface/device_table.h"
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

// clang-format off
#define SWARMANOID_FOOTBOT_DEVICES(SENSOR, ACTUATOR)                                                              \
  SENSOR(kProximity, "footbot_proximity", CCI_FootBotProximitySensor, proximity)                                  \
  SENSOR(kMotorGround, "footbot_motor_ground", CCI_FootBotMotorGroundSensor, motor_ground)                        \
  SENSOR(kBaseGround, "footbot_base_ground", CCI_FootBotBaseGroundSensor, base_ground)                            \
  SENSOR(kLight, "footbot_light", CCI_FootBotLightSensor, light)                                                  \
  SENSOR(kOmnidirectionalCamera, "colored_blob_omnidirectional_camera",                                           \
         CCI_ColoredBlobOmnidirectionalCameraSensor, omni_camera)                                                 \
  SENSOR(kCeilingCamera, "colored_blob_perspective_camera", CCI_ColoredBlobPerspectiveCameraSensor,               \
         ceiling_camera)                                                                                          \
  SENSOR(kRangeAndBearingSensor, "range_and_bearing", CCI_RangeAndBearingSensor, rab_sensor)                      \
  SENSOR(kDistanceScannerSensor, "footbot_distance_scanner", CCI_FootBotDistanceScannerSensor, scanner_sensor)    \
  SENSOR(kGripperSensor, "footbot_gripper", CCI_FootBotGripperSensor, gripper_sensor)                             \
  SENSOR(kTurretEncoder, "footbot_turret_encoder", CCI_FootBotTurretEncoderSensor, turret_encoder)                \
  SENSOR(kWheelsSensor, "differential_steering", CCI_DifferentialSteeringSensor, wheels_sensor)                   \
  SENSOR(kBattery, "battery", CCI_BatterySensor, battery)                                                         \
  SENSOR(kPositioning, "positioning", CCI_PositioningSensor, positioning)                                         \
  SENSOR(kTurretTorque, "footbot_turret_torque", CCI_FootBotTurretTorqueSensor, turret_torque)                    \
  ACTUATOR(kWheels, "differential_steering", CCI_DifferentialSteeringActuator, wheels)                            \
  ACTUATOR(kLEDs, "leds", CCI_LEDsActuator, leds)                                                                 \
  ACTUATOR(kBeacon, "footbot_beacon", CCI_FootBotBeaconActuator, beacon)                                          \
  ACTUATOR(kGripper, "footbot_gripper", CCI_FootBotGripperActuator, gripper)                                      \
  ACTUATOR(kTurret, "footbot_turret", CCI_FootBotTurretActuator, turret)                                          \
  ACTUATOR(kRangeAndBearingActuator, "range_and_bearing", CCI_RangeAndBearingActuator, rab_actuator)              \
  ACTUATOR(kDistanceScanner, "footbot_distance_scanner", CCI_FootBotDistanceScannerActuator, scanner)
// clang-format on

namespace swarmanoid {
SWARMANOID_DEFINE_DEVICE_TABLE(FootBotDevice, FootBotDevices, "foot-bot", SWARMANOID_FOOTBOT_DEVICES)
}  // namespace swarmanoid
