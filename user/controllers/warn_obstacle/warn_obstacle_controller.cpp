// warn_obstacle_controller: diffusion (random walk, then obstacle avoidance) with WarnObstacle
// last in the sequence: it writes only the LEDs, so the wheels stay the avoidance's.
#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/behavioral_toolkit/ci_sequence_behavior.h"
#include "user/behaviors/obstacle_avoidance.h"
#include "user/behaviors/random_walk.h"
#include "user/controllers/warn_obstacle/warn_obstacle.h"

namespace swarmanoid::user {

class WarnDiffusion : public CCI_SequenceBehavior<CCI_FootBotState> {
 public:
  WarnDiffusion() : CCI_SequenceBehavior("warn_diffusion") {
    Add(std::make_unique<behaviors::RandomWalk>());         // always drives the wheels
    Add(std::make_unique<behaviors::ObstacleAvoidance>());  // overrides them near obstacles
    Add(std::make_unique<WarnObstacle>());                  // writes only the LEDs
  }
};

class WarnObstacleController : public CCI_BehaviorController<CCI_FootBotState> {
 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<WarnDiffusion>();
  }
};

}  // namespace swarmanoid::user

SWARMANOID_REGISTER_CONTROLLER(swarmanoid::user::WarnObstacleController,
    {.name = "warn_obstacle_controller",
     .short_description = "Diffusion whose LEDs turn red while an obstacle is close",
     .parameters = swarmanoid::user::WarnDiffusion().Parameters()})
