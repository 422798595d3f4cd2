// Out-of-line virtual destructors of the hand-bot's device interfaces: they anchor each
// interface's type information in the common library, so dynamic_cast works across plugins.
#include "common/robots/handbot/ci_handbot_arms_actuator.h"
#include "common/robots/handbot/ci_handbot_gripper_proximity_sensor.h"
#include "common/robots/handbot/ci_handbot_grippers_actuator.h"
#include "common/robots/handbot/ci_handbot_head_camera_sensor.h"
#include "common/robots/handbot/ci_handbot_rope_launcher_actuator.h"

namespace swarmanoid {

CCI_HandBotArmsActuator::~CCI_HandBotArmsActuator() = default;
CCI_HandBotArmsSensor::~CCI_HandBotArmsSensor() = default;
CCI_HandBotRopeLauncherSensor::~CCI_HandBotRopeLauncherSensor() = default;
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

}  // namespace swarmanoid
