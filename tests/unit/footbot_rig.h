#pragma once
// A hand-made foot-bot (robot_rig.h): every device of its table, an LED ring of 12.
#include <cstdint>
#include <set>
#include <string>

#include "common/robots/footbot/ci_footbot_state.h"
#include "unit/robot_rig.h"

namespace swarmanoid::testing {

class FootBotRig : public RobotRig<FootBotRig, CCI_FootBotState> {
 public:
  explicit FootBotRig(std::set<std::string> without = {}, std::uint64_t seed = 42)
      : RobotRig("fb0", std::move(without), seed) {
    leds.Resize(12);
    WireInto(controller);
  }

  // Sets every proximity reading to 0, then `value` on sensor `index`.
  void SetOnlyProximity(std::size_t index, double value) {
    for (auto& r : proximity.Set()) r.value = 0.0;
    proximity.Set()[index].value = value;
  }

  SWARMANOID_RIG_DEVICES(SWARMANOID_FOOTBOT_DEVICES)
};

}  // namespace swarmanoid::testing
