#pragma once
#include <array>
#include <cstddef>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The infrared proximity sensors in the hand-bot's two grippers: 12 per gripper, around the
// gripper's axis, sensor j at j * 30 degrees. Values in [0, 1] (0 = nothing, 1 = contact).
class CCI_HandBotGripperProximitySensor : public CCI_Sensor {
 public:
  static constexpr std::size_t kNumPerGripper = 12;
  struct Reading {
    double value = 0.0;   // [0, 1]
    math::Radians angle;  // about the gripper's axis
  };
  using GripperReadings = std::array<Reading, kNumPerGripper>;

  CCI_HandBotGripperProximitySensor();
  ~CCI_HandBotGripperProximitySensor() override;
  const GripperReadings& GetLeftReadings() const { return left_; }
  const GripperReadings& GetRightReadings() const { return right_; }

 protected:
  GripperReadings left_, right_;
};

// The robot-side HandBotGripperProximitySensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_HandBotGripperProximitySensor> final : public CCI_HandBotGripperProximitySensor {
 public:
  GripperReadings& Left() { return left_; }
  GripperReadings& Right() { return right_; }
  // Nothing near either gripper.
  void Clear() {
    for (auto& r : left_) r.value = 0.0;
    for (auto& r : right_) r.value = 0.0;
  }
};

}  // namespace swarmanoid
