#pragma once
// footbot_diffusion_bt — random walk with obstacle avoidance built from the behavior repository
// (compare footbot_diffusion, the same idea as one monolithic controller).
//
// Each tick: ReadState → RandomWalkAvoidance (random walk, then obstacle avoidance, which
// overrides the wheels only when it sees an obstacle) → ApplyState.
//
// <params> takes the parameters of random_walk_* and obstacle_avoidance_* (see
// docs/behaviors.md), or root_behavior="..." to run another registered behavior instead.
// Defined in the header so that the unit tests can drive it without loading the library.
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "user/behaviors/random_walk_avoidance.h"

namespace swarmanoid::user {

class FootBotDiffusionBT : public CCI_BehaviorController<CCI_FootBotState> {
 public:
  // The parameters of the default root behavior, for the registration record.
  static std::vector<ParameterSpec> DeclaredParameters() {
    std::vector<ParameterSpec> specs = {
        {kRootBehaviorAttribute, "string", "random_walk_avoidance", "",
         "the repository behavior to run"}};
    AppendParameters(specs, behaviors::RandomWalkAvoidance().Parameters());
    return specs;
  }

 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<behaviors::RandomWalkAvoidance>();
  }
};

}  // namespace swarmanoid::user
