#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The robot's pose in the arena frame (a simulated GPS, or a tracking system on real robots).
class CCI_PositioningSensor : public CCI_Sensor {
 public:
  struct Reading {
    math::Vector3 position_m = math::Vector3::Zero();           // metres, arena frame
    math::Quaternion orientation = math::Quaternion::Identity();  // arena frame
  };
  ~CCI_PositioningSensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The robot-side PositioningSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_PositioningSensor> final : public CCI_PositioningSensor {
 public:
  Reading& Set() { return reading_; }
};

}  // namespace swarmanoid
