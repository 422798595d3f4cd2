#pragma once
// The eye-bot's devices: one row each (common/control_interface/device_table.h):
// (id in CCI_EyeBotState::Device, XML element, CCI interface, name in code).
#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/control_interface/device_table.h"
#include "common/robots/eyebot/ci_eyebot_attitude_sensor.h"
#include "common/robots/eyebot/ci_eyebot_ceiling_attachment.h"
#include "common/robots/eyebot/ci_eyebot_distance_scanner_sensor.h"
#include "common/robots/eyebot/ci_eyebot_flight_actuator.h"
#include "common/robots/eyebot/ci_eyebot_pan_tilt_camera.h"
#include "common/robots/eyebot/ci_eyebot_rgb_light_actuator.h"

// clang-format off
#define SWARMANOID_EYEBOT_DEVICES(SENSOR, ACTUATOR)                                                                 \
  SENSOR(kAttitude, "eyebot_attitude", CCI_EyeBotAttitudeSensor, attitude)                                          \
  SENSOR(kAltitude, "eyebot_altitude", CCI_EyeBotAltitudeSensor, altitude)                                          \
  SENSOR(kCeilingAttachmentSensor, "eyebot_ceiling_attachment", CCI_EyeBotCeilingAttachmentSensor, attached)        \
  SENSOR(kPanTiltCameraSensor, "eyebot_pan_tilt_camera", CCI_EyeBotPanTiltCameraSensor, camera_sensor)              \
  SENSOR(kDistanceScanner, "eyebot_distance_scanner", CCI_EyeBotDistanceScannerSensor, scanner)                     \
  SENSOR(kRangeAndBearingSensor, "range_and_bearing", CCI_RangeAndBearingSensor, rab_sensor)                        \
  SENSOR(kPositioning, "positioning", CCI_PositioningSensor, positioning)                                           \
  SENSOR(kBattery, "battery", CCI_BatterySensor, battery)                                                           \
  ACTUATOR(kFlight, "eyebot_flight", CCI_EyeBotFlightActuator, flight)                                              \
  ACTUATOR(kCeilingAttachment, "eyebot_ceiling_attachment", CCI_EyeBotCeilingAttachmentActuator, ceiling)           \
  ACTUATOR(kPanTiltCamera, "eyebot_pan_tilt_camera", CCI_EyeBotPanTiltCameraActuator, camera)                       \
  ACTUATOR(kRGBLight, "eyebot_rgb_light", CCI_EyeBotRGBLightActuator, light)                                        \
  ACTUATOR(kRangeAndBearingActuator, "range_and_bearing", CCI_RangeAndBearingActuator, rab_actuator)                \
  ACTUATOR(kDistanceScannerActuator, "eyebot_distance_scanner", CCI_EyeBotDistanceScannerActuator, scanner_actuator) \
  ACTUATOR(kLEDs, "leds", CCI_LEDsActuator, leds)
// clang-format on

namespace swarmanoid {
SWARMANOID_DEFINE_DEVICE_TABLE(EyeBotDevice, EyeBotDevices, "eye-bot", SWARMANOID_EYEBOT_DEVICES)
}  // namespace swarmanoid
