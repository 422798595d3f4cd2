#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"

namespace swarmanoid {

class CCI_BatterySensor : public CCI_Sensor {
 public:
  struct Reading {
    double available_charge = 1.0;  // [0, 1] of full
    double time_left_s = 0.0;       // seconds at the current drain; < 0 when unknown
  };
  ~CCI_BatterySensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The robot-side BatterySensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_BatterySensor> final : public CCI_BatterySensor {
 public:
  Reading& Set() { return reading_; }
};

}  // namespace swarmanoid
