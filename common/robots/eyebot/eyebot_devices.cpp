// Out-of-line virtual destructors of the eye-bot's device interfaces: they anchor each
// interface's type information in the common library, so dynamic_cast works across plugins.
#include "common/robots/eyebot/ci_eyebot_attitude_sensor.h"
#include "common/robots/eyebot/ci_eyebot_ceiling_attachment.h"
#include "common/robots/eyebot/ci_eyebot_distance_scanner_sensor.h"
#include "common/robots/eyebot/ci_eyebot_flight_actuator.h"
#include "common/robots/eyebot/ci_eyebot_light_sensor.h"
#include "common/robots/eyebot/ci_eyebot_pan_tilt_camera.h"
#include "common/robots/eyebot/ci_eyebot_rgb_light_actuator.h"

namespace swarmanoid {

CCI_EyeBotDistanceScannerActuator::~CCI_EyeBotDistanceScannerActuator() = default;
CCI_EyeBotFlightActuator::~CCI_EyeBotFlightActuator() = default;
CCI_EyeBotAttitudeSensor::~CCI_EyeBotAttitudeSensor() = default;
CCI_EyeBotAltitudeSensor::~CCI_EyeBotAltitudeSensor() = default;
CCI_EyeBotCeilingAttachmentActuator::~CCI_EyeBotCeilingAttachmentActuator() = default;
CCI_EyeBotCeilingAttachmentSensor::~CCI_EyeBotCeilingAttachmentSensor() = default;
CCI_EyeBotPanTiltCameraSensor::~CCI_EyeBotPanTiltCameraSensor() = default;
CCI_EyeBotPanTiltCameraActuator::~CCI_EyeBotPanTiltCameraActuator() = default;
CCI_EyeBotRGBLightActuator::~CCI_EyeBotRGBLightActuator() = default;
CCI_EyeBotDistanceScannerSensor::~CCI_EyeBotDistanceScannerSensor() = default;

CCI_EyeBotLightSensor::CCI_EyeBotLightSensor() {
  for (std::size_t i = 0; i < kNumSensors; ++i)
    readings_[i].angle =
        math::Radians((static_cast<double>(i) + 0.5) * math::kTwoPi / static_cast<double>(kNumSensors)).SignedNormalized();
}
CCI_EyeBotLightSensor::~CCI_EyeBotLightSensor() = default;

}  // namespace swarmanoid
