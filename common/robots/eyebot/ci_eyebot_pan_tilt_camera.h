#pragma once
#include <vector>

#include "common/control_interface/ci_colored_blob.h"
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The eye-bot's downward pan-tilt camera. Blobs are projected onto the ground: angle from the
// eye-bot's front and horizontal distance from the point below it. Off until enabled.
class CCI_EyeBotPanTiltCameraSensor : public CCI_Sensor {
 public:
  CCI_EyeBotPanTiltCameraSensor() { enabled_ = false; }
  ~CCI_EyeBotPanTiltCameraSensor() override;
  const std::vector<ColoredBlob>& GetBlobs() const { return blobs_; }
  math::Radians GetPan() const { return pan_; }    // about the vertical axis, CCW
  math::Radians GetTilt() const { return tilt_; }  // from straight down

 protected:
  std::vector<ColoredBlob> blobs_;
  math::Radians pan_, tilt_;
};

class CCI_EyeBotPanTiltCameraActuator : public CCI_Actuator {
 public:
  ~CCI_EyeBotPanTiltCameraActuator() override;
  void SetPan(math::Radians pan) { pan_ = pan; }
  void SetTilt(math::Radians tilt) { tilt_ = tilt; }
  math::Radians GetPan() const { return pan_; }    // about the vertical axis, CCW
  math::Radians GetTilt() const { return tilt_; }  // from straight down
  void Reset() override { pan_ = tilt_ = math::Radians(0); }

 protected:
  math::Radians pan_, tilt_;
};

// The robot-side EyeBotPanTiltCameraSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_EyeBotPanTiltCameraSensor> final : public CCI_EyeBotPanTiltCameraSensor {
 public:
  std::vector<ColoredBlob>& Set() { return blobs_; }
  void SetPan(math::Radians pan) { pan_ = pan; }
  void SetTilt(math::Radians tilt) { tilt_ = tilt; }
};

}  // namespace swarmanoid
