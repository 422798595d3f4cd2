#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"

namespace swarmanoid {

// The eye-bot's magnet for hanging from a ferrous ceiling (saving the energy of hovering).
class CCI_EyeBotCeilingAttachmentActuator : public CCI_Actuator {
 public:
  ~CCI_EyeBotCeilingAttachmentActuator() override;
  void Attach() { attach_ = true; }
  void Detach() { attach_ = false; }
  bool WantsAttached() const { return attach_; }
  void Reset() override { attach_ = false; }

 protected:
  bool attach_ = false;
};

class CCI_EyeBotCeilingAttachmentSensor : public CCI_Sensor {
 public:
  ~CCI_EyeBotCeilingAttachmentSensor() override;
  bool IsAttached() const { return attached_; }

 protected:
  bool attached_ = false;
};

// The robot-side EyeBotCeilingAttachmentSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_EyeBotCeilingAttachmentSensor> final : public CCI_EyeBotCeilingAttachmentSensor {
 public:
  void Set(bool attached) { attached_ = attached; }
};

}  // namespace swarmanoid
