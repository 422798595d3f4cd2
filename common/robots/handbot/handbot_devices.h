#pragma once
// The hand-bot's devices: one row each (common/control_interface/device_table.h):
// (id in CCI_HandBotState::Device, XML element, CCI interface, name in code).
#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/control_interface/device_table.h"
#include "common/robots/handbot/ci_handbot_arms_actuator.h"
#include "common/robots/handbot/ci_handbot_gripper_proximity_sensor.h"
#include "common/robots/handbot/ci_handbot_grippers_actuator.h"
#include "common/robots/handbot/ci_handbot_head_camera_sensor.h"
#include "common/robots/handbot/ci_handbot_rope_launcher_actuator.h"

// clang-format off
#define SWARMANOID_HANDBOT_DEVICES(SENSOR, ACTUATOR)                                                          \
  SENSOR(kGripperProximity, "handbot_gripper_proximity", CCI_HandBotGripperProximitySensor, proximity)        \
  SENSOR(kHeadCamera, "handbot_head_camera", CCI_HandBotHeadCameraSensor, head_camera)                        \
  SENSOR(kArmsSensor, "handbot_arms", CCI_HandBotArmsSensor, arms_sensor)                                     \
  SENSOR(kRopeSensor, "handbot_rope_launcher", CCI_HandBotRopeLauncherSensor, rope_sensor)                    \
  SENSOR(kRangeAndBearingSensor, "range_and_bearing", CCI_RangeAndBearingSensor, rab_sensor)                  \
  SENSOR(kPositioning, "positioning", CCI_PositioningSensor, positioning)                                     \
  SENSOR(kBattery, "battery", CCI_BatterySensor, battery)                                                     \
  ACTUATOR(kArms, "handbot_arms", CCI_HandBotArmsActuator, arms)                                              \
  ACTUATOR(kGrippers, "handbot_grippers", CCI_HandBotGrippersActuator, grippers)                              \
  ACTUATOR(kRopeLauncher, "handbot_rope_launcher", CCI_HandBotRopeLauncherActuator, rope)                     \
  ACTUATOR(kLEDs, "leds", CCI_LEDsActuator, leds)                                                             \
  ACTUATOR(kRangeAndBearingActuator, "range_and_bearing", CCI_RangeAndBearingActuator, rab_actuator)
// clang-format on

namespace swarmanoid {
SWARMANOID_DEFINE_DEVICE_TABLE(HandBotDevice, HandBotDevices, "hand-bot", SWARMANOID_HANDBOT_DEVICES)
}  // namespace swarmanoid
