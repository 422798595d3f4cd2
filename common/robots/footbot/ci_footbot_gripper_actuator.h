#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The foot-bot's gripper, on the turret. The aperture is the angle of the jaws: 0 closed, pi/2
// fully open. Locking closes the jaws on whatever is in front (the gripper holds it).
class CCI_FootBotGripperActuator : public CCI_Actuator {
 public:
  static constexpr math::Radians kOpen = math::Radians(math::kPi / 2);
  static constexpr math::Radians kClosed = math::Radians(0.0);

  ~CCI_FootBotGripperActuator() override;
  void SetAperture(math::Radians aperture) { aperture_ = aperture; locked_ = false; }
  void Open() { SetAperture(kOpen); }
  void Lock() { aperture_ = kClosed; locked_ = true; }
  void Unlock() { SetAperture(kOpen); }
  math::Radians GetAperture() const { return aperture_; }  // radians, [0, pi/2]
  bool IsLocked() const { return locked_; }
  void Reset() override { SetAperture(kOpen); }

 protected:
  math::Radians aperture_ = kOpen;
  bool locked_ = false;
};

// What the gripper is doing: its jaws' aperture and whether it holds something.
class CCI_FootBotGripperSensor : public CCI_Sensor {
 public:
  struct Reading {
    math::Radians aperture;  // radians, 0 closed, pi/2 open
    bool gripping = false;   // true while an object is held
    bool gripped = false;    // true while another robot's gripper holds this robot's ring
  };
  ~CCI_FootBotGripperSensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The robot-side FootBotGripperSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotGripperSensor> final : public CCI_FootBotGripperSensor {
 public:
  Reading& Set() { return reading_; }
};

}  // namespace swarmanoid
