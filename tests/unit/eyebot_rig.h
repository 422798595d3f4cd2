#pragma once
// A hand-made eye-bot (robot_rig.h): every device of its table, its one-LED ring (the bottom
// RGB light).
#include <cstdint>
#include <set>
#include <string>

#include "common/robots/eyebot/ci_eyebot_state.h"
#include "unit/robot_rig.h"

namespace swarmanoid::testing {

class EyeBotRig : public RobotRig<EyeBotRig, CCI_EyeBotState> {
 public:
  explicit EyeBotRig(std::set<std::string> without = {}, std::uint64_t seed = 42)
      : RobotRig("eb0", std::move(without), seed) {
    leds.Resize(1);
    WireInto(controller);
  }

  SWARMANOID_RIG_DEVICES(SWARMANOID_EYEBOT_DEVICES)
};

}  // namespace swarmanoid::testing
