#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/utility/color.h"

namespace swarmanoid {

// The RGB beacon on top of the foot-bot, seen by ceiling-facing and eye-bot cameras.
class CCI_FootBotBeaconActuator : public CCI_Actuator {
 public:
  ~CCI_FootBotBeaconActuator() override;
  void SetColor(Color color) { color_ = color; }
  Color GetColor() const { return color_; }
  void Reset() override { color_ = Color::Black(); }

 protected:
  Color color_ = Color::Black();
};

}  // namespace swarmanoid
