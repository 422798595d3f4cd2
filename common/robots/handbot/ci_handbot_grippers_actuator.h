#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The two grippers at the ends of the hand-bot's arms. Each rotates about its arm's axis and
// opens its jaws (aperture 0 = closed, pi/2 = open).
class CCI_HandBotGrippersActuator : public CCI_Actuator {
 public:
  enum class Side { kLeft = 0, kRight = 1 };
  struct Command {
    math::Radians rotation;                        // radians about the arm's axis
    math::Radians aperture{math::kPi / 2};         // radians, [0, pi/2]
  };

  ~CCI_HandBotGrippersActuator() override;
  void SetGripper(Side side, Command command) { commands_[static_cast<int>(side)] = command; }
  const Command& GetGripper(Side side) const { return commands_[static_cast<int>(side)]; }
  void Reset() override { commands_[0] = commands_[1] = Command{}; }

 protected:
  Command commands_[2];
};

}  // namespace swarmanoid
