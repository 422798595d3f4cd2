#pragma once
// The e-puck's devices: one row each (common/control_interface/device_table.h):
// (id in CCI_EPuckState::Device, XML element, CCI interface, name in code). Its wheels, LEDs,
// range and bearing, omnidirectional camera, positioning and battery are the devices several
// robots share; its proximity ring and ground sensors are its own.
#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/control_interface/device_table.h"
#include "common/robots/epuck/ci_epuck_ground_sensor.h"
#include "common/robots/epuck/ci_epuck_proximity_sensor.h"

// clang-format off
#define SWARMANOID_EPUCK_DEVICES(SENSOR, ACTUATOR)                                                            \
  SENSOR(kProximity, "epuck_proximity", CCI_EPuckProximitySensor, proximity)                                  \
  SENSOR(kGround, "epuck_ground", CCI_EPuckGroundSensor, ground)                                              \
  SENSOR(kOmnidirectionalCamera, "colored_blob_omnidirectional_camera",                                       \
         CCI_ColoredBlobOmnidirectionalCameraSensor, omni_camera)                                             \
  SENSOR(kRangeAndBearingSensor, "range_and_bearing", CCI_RangeAndBearingSensor, rab_sensor)                  \
  SENSOR(kWheelsSensor, "differential_steering", CCI_DifferentialSteeringSensor, wheels_sensor)               \
  SENSOR(kPositioning, "positioning", CCI_PositioningSensor, positioning)                                     \
  SENSOR(kBattery, "battery", CCI_BatterySensor, battery)                                                     \
  ACTUATOR(kWheels, "differential_steering", CCI_DifferentialSteeringActuator, wheels)                        \
  ACTUATOR(kLEDs, "leds", CCI_LEDsActuator, leds)                                                             \
  ACTUATOR(kRangeAndBearingActuator, "range_and_bearing", CCI_RangeAndBearingActuator, rab_actuator)
// clang-format on

namespace swarmanoid {
SWARMANOID_DEFINE_DEVICE_TABLE(EPuckDevice, EPuckDevices, "e-puck", SWARMANOID_EPUCK_DEVICES)
}  // namespace swarmanoid
