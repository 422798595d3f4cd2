#pragma once
#include <vector>

#include "common/control_interface/ci_colored_blob.h"
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"

namespace swarmanoid {

// A perspective camera reduced to coloured blobs. On the foot-bot it looks up at the ceiling;
// each blob is projected onto the ground plane: its angle and distance are the horizontal offset
// of the light from the robot's centre. Off until enabled.
class CCI_ColoredBlobPerspectiveCameraSensor : public CCI_Sensor {
 public:
  CCI_ColoredBlobPerspectiveCameraSensor() { enabled_ = false; }
  ~CCI_ColoredBlobPerspectiveCameraSensor() override;
  const std::vector<ColoredBlob>& GetBlobs() const { return blobs_; }

 protected:
  std::vector<ColoredBlob> blobs_;
};

// The robot-side ColoredBlobPerspectiveCameraSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_ColoredBlobPerspectiveCameraSensor> final : public CCI_ColoredBlobPerspectiveCameraSensor {
 public:
  std::vector<ColoredBlob>& Set() { return blobs_; }
};

}  // namespace swarmanoid
