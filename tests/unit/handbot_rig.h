#pragma once
// A hand-made hand-bot (robot_rig.h): every device of its table, an LED ring of 12.
#include <cstdint>
#include <set>
#include <string>

#include "common/robots/handbot/ci_handbot_state.h"
#include "unit/robot_rig.h"

namespace swarmanoid::testing {

class HandBotRig : public RobotRig<HandBotRig, CCI_HandBotState> {
 public:
  explicit HandBotRig(std::set<std::string> without = {}, std::uint64_t seed = 42)
      : RobotRig("hb0", std::move(without), seed) {
    leds.Resize(12);
    WireInto(controller);
  }

  SWARMANOID_RIG_DEVICES(SWARMANOID_HANDBOT_DEVICES)
};

}  // namespace swarmanoid::testing
