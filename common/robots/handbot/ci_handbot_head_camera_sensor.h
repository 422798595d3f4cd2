#pragma once
#include <vector>

#include "common/control_interface/ci_colored_blob.h"
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"

namespace swarmanoid {

// The hand-bot's head camera, reduced to coloured blobs in the head's frame (angle from the head's
// front, distance on the head's horizontal plane). Off until enabled.
class CCI_HandBotHeadCameraSensor : public CCI_Sensor {
 public:
  CCI_HandBotHeadCameraSensor() { enabled_ = false; }
  ~CCI_HandBotHeadCameraSensor() override;
  const std::vector<ColoredBlob>& GetBlobs() const { return blobs_; }

 protected:
  std::vector<ColoredBlob> blobs_;
};

// The robot-side HandBotHeadCameraSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_HandBotHeadCameraSensor> final : public CCI_HandBotHeadCameraSensor {
 public:
  std::vector<ColoredBlob>& Set() { return blobs_; }
};

}  // namespace swarmanoid
