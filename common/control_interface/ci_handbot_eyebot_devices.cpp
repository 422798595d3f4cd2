// Out-of-line virtual destructors of the hand-bot's and the eye-bot's device interfaces (see
// ci_footbot_devices.cpp for why).
#include "common/control_interface/ci_eyebot_attitude_sensor.h"
#include "common/control_interface/ci_eyebot_ceiling_attachment.h"
#include "common/control_interface/ci_eyebot_distance_scanner_sensor.h"
#include "common/control_interface/ci_eyebot_flight_actuator.h"
#include "common/control_interface/ci_eyebot_pan_tilt_camera.h"
#include "common/control_interface/ci_eyebot_rgb_light_actuator.h"
#include "common/control_interface/ci_handbot_arms_actuator.h"
#include "common/control_interface/ci_handbot_gripper_proximity_sensor.h"
#include "common/control_interface/ci_handbot_grippers_actuator.h"
#include "common/control_interface/ci_handbot_head_camera_sensor.h"
#include "common/control_interface/ci_handbot_rope_launcher_actuator.h"

namespace swarmanoid {

CCI_HandBotArmsActuator::~CCI_HandBotArmsActuator() = default;
CCI_HandBotArmsSensor::~CCI_HandBotArmsSensor() = default;
CCI_HandBotRopeLauncherSensor::~CCI_HandBotRopeLauncherSensor() = default;
CCI_EyeBotDistanceScannerActuator::~CCI_EyeBotDistanceScannerActuator() = default;
CCI_HandBotGrippersActuator::~CCI_HandBotGrippersActuator() = default;

CCI_HandBotGripperProximitySensor::CCI_HandBotGripperProximitySensor() {
  for (std::size_t j = 0; j < kNumPerGripper; ++j) {
    const math::Radians angle(static_cast<double>(j) * math::kTwoPi / kNumPerGripper);
    left_[j].angle = right_[j].angle = angle.SignedNormalized();
  }
}
CCI_HandBotGripperProximitySensor::~CCI_HandBotGripperProximitySensor() = default;
CCI_HandBotRopeLauncherActuator::~CCI_HandBotRopeLauncherActuator() = default;
CCI_HandBotHeadCameraSensor::~CCI_HandBotHeadCameraSensor() = default;

CCI_EyeBotFlightActuator::~CCI_EyeBotFlightActuator() = default;
CCI_EyeBotAttitudeSensor::~CCI_EyeBotAttitudeSensor() = default;
CCI_EyeBotAltitudeSensor::~CCI_EyeBotAltitudeSensor() = default;
CCI_EyeBotCeilingAttachmentActuator::~CCI_EyeBotCeilingAttachmentActuator() = default;
CCI_EyeBotCeilingAttachmentSensor::~CCI_EyeBotCeilingAttachmentSensor() = default;
CCI_EyeBotPanTiltCameraSensor::~CCI_EyeBotPanTiltCameraSensor() = default;
CCI_EyeBotPanTiltCameraActuator::~CCI_EyeBotPanTiltCameraActuator() = default;
CCI_EyeBotRGBLightActuator::~CCI_EyeBotRGBLightActuator() = default;
CCI_EyeBotDistanceScannerSensor::~CCI_EyeBotDistanceScannerSensor() = default;

}  // namespace swarmanoid
