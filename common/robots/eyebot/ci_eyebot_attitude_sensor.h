#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The eye-bot's inertial attitude estimate.
class CCI_EyeBotAttitudeSensor : public CCI_Sensor {
 public:
  struct Reading {
    math::Radians roll, pitch, yaw;  // radians, ZYX convention, arena frame
  };
  ~CCI_EyeBotAttitudeSensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The eye-bot's height above the ground.
class CCI_EyeBotAltitudeSensor : public CCI_Sensor {
 public:
  ~CCI_EyeBotAltitudeSensor() override;
  double GetAltitude() const { return altitude_m_; }  // metres above the ground

 protected:
  double altitude_m_ = 0.0;
};

// The robot-side EyeBotAttitudeSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_EyeBotAttitudeSensor> final : public CCI_EyeBotAttitudeSensor {
 public:
  Reading& Set() { return reading_; }
};

// The robot-side EyeBotAltitudeSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_EyeBotAltitudeSensor> final : public CCI_EyeBotAltitudeSensor {
 public:
  void Set(double altitude_m) { altitude_m_ = altitude_m; }
};

}  // namespace swarmanoid
