#pragma once
#include <vector>

#include "common/control_interface/ci_colored_blob.h"
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"

namespace swarmanoid {

// The foot-bot's omnidirectional camera (a camera looking up into a conic mirror), reduced to the
// coloured blobs it sees around the robot. Off until enabled (Enable/Disable): a disabled camera
// has no blobs.
class CCI_ColoredBlobOmnidirectionalCameraSensor : public CCI_Sensor {
 public:
  CCI_ColoredBlobOmnidirectionalCameraSensor() { enabled_ = false; }
  ~CCI_ColoredBlobOmnidirectionalCameraSensor() override;
  const std::vector<ColoredBlob>& GetBlobs() const { return blobs_; }

 protected:
  std::vector<ColoredBlob> blobs_;
};

// The robot-side ColoredBlobOmnidirectionalCameraSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_ColoredBlobOmnidirectionalCameraSensor> final : public CCI_ColoredBlobOmnidirectionalCameraSensor {
 public:
  std::vector<ColoredBlob>& Set() { return blobs_; }
};

}  // namespace swarmanoid
