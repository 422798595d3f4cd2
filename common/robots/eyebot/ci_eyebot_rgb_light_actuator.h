#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/utility/color.h"

namespace swarmanoid {

// The eye-bot's downward RGB light, seen by foot-bots' ceiling cameras.
class CCI_EyeBotRGBLightActuator : public CCI_Actuator {
 public:
  ~CCI_EyeBotRGBLightActuator() override;
  void SetColor(Color color) { color_ = color; }
  Color GetColor() const { return color_; }
  void Reset() override { color_ = Color::Black(); }

 protected:
  Color color_ = Color::Black();
};

}  // namespace swarmanoid
