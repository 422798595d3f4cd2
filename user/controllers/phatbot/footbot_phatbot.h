#pragma once
// footbot_phatbot_controller — a foot-bot of the phat-bot, built from the behavior repository.
// Its root behavior is assemble_and_move (assemble, then push or pull: see
// user/behaviors/assemble_and_move.h) unless <params root_behavior="..."> picks another
// registered behavior: assemble, push, pull, random_walk, ...
//
// Devices: differential_steering, leds, footbot_gripper (actuators); footbot_proximity,
// footbot_light, colored_blob_omnidirectional_camera, footbot_gripper, footbot_turret_encoder
// (sensors). Leave the turret passive (no footbot_turret actuator): a gripped robot's body then
// turns freely under its turret.
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "user/behaviors/assemble.h"
#include "user/behaviors/assemble_and_move.h"
#include "user/behaviors/push_pull.h"

namespace swarmanoid::user {

class FootBotPhatBot : public CCI_BehaviorController<CCI_FootBotState> {
 public:
  static std::vector<ParameterSpec> DeclaredParameters() {
    std::vector<ParameterSpec> specs = {
        {kRootBehaviorAttribute, "string", "assemble_and_move", "", "the repository behavior to run"}};
    AppendParameters(specs, behaviors::AssembleAndMove().Parameters());
    return specs;
  }

 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<behaviors::AssembleAndMove>();
  }
};

}  // namespace swarmanoid::user
