#pragma once
// The common control interface (CCI): what a controller sees of its robot. Sensors and actuators
// are interfaces with their data held here, so that the simulator's implementation and the
// robot's implementation only fill readings in (sensors) or read commands out (actuators).
#include <string>

#include "common/configuration/config_node.h"

namespace swarmanoid {

class CCI_Sensor {
 public:
  virtual ~CCI_Sensor();
  // The XML block of this sensor (<footbot_proximity implementation=... noise_level=.../>).
  virtual void Init(const ConfigNode& node);
  virtual void Reset() {}
  // Turns the sensor on or off (cameras); an off sensor keeps its last readings empty.
  virtual void Enable() { enabled_ = true; }
  virtual void Disable() { enabled_ = false; }
  bool IsEnabled() const { return enabled_; }

 protected:
  bool enabled_ = true;
};

class CCI_Actuator {
 public:
  virtual ~CCI_Actuator();
  virtual void Init(const ConfigNode& node);
  virtual void Reset() {}
};

}  // namespace swarmanoid
