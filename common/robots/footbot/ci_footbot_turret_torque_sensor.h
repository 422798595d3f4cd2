#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/vectors.h"

namespace swarmanoid {

// The force sensor between the foot-bot's turret and its body: how hard what the gripper holds
// pulls the robot (its traction), and the torque it puts on the turret. Zero while the gripper
// holds nothing and nothing holds the robot.
class CCI_FootBotTurretTorqueSensor : public CCI_Sensor {
 public:
  struct Reading {
    math::Vector2 traction_n = math::Vector2::Zero();  // N, robot frame (x = front, y = left)
    double torque_n_m = 0.0;                            // N m about the vertical axis, CCW > 0
  };
  ~CCI_FootBotTurretTorqueSensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The robot-side FootBotTurretTorqueSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotTurretTorqueSensor> final : public CCI_FootBotTurretTorqueSensor {
 public:
  Reading& Set() { return reading_; }
};

}  // namespace swarmanoid
