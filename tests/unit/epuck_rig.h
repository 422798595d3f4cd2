#pragma once
// A hand-made e-puck (robot_rig.h): every device of its table, its 9 LEDs (the ring and the
// body LED).
#include <cstdint>
#include <set>
#include <string>

#include "common/robots/epuck/ci_epuck_state.h"
#include "unit/robot_rig.h"

namespace swarmanoid::testing {

class EPuckRig : public RobotRig<EPuckRig, CCI_EPuckState> {
 public:
  explicit EPuckRig(std::set<std::string> without = {}, std::uint64_t seed = 42)
      : RobotRig("ep0", std::move(without), seed) {
    leds.Resize(9);
    WireInto(controller);
  }

  SWARMANOID_RIG_DEVICES(SWARMANOID_EPUCK_DEVICES)
};

}  // namespace swarmanoid::testing
