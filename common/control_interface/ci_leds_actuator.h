#pragma once
#include <cstddef>
#include <vector>

#include "common/control_interface/ci_sensor.h"
#include "common/utility/color.h"

namespace swarmanoid {

// A ring of RGB LEDs. The foot-bot has 12, numbered counter-clockwise from the front (seen from
// above), LED 0 at +15 degrees; the simulator sizes the ring from the robot's entity.
class CCI_LEDsActuator : public CCI_Actuator {
 public:
  ~CCI_LEDsActuator() override;
  std::size_t NumLEDs() const { return colors_.size(); }
  void SetSingleColor(std::size_t index, Color color);
  void SetAllColors(Color color) {
    for (auto& c : colors_) c = color;
  }
  const std::vector<Color>& Colors() const { return colors_; }

  // For implementations: the ring's size.
  void Resize(std::size_t count) { colors_.assign(count, Color::Black()); }

 protected:
  std::vector<Color> colors_;
};

}  // namespace swarmanoid
