#pragma once
// handbot_phatbot_controller — the hand-bot of the phat-bot. Root behavior handbot_slots (the
// slot protocol on its LED ring) or, with root_behavior="handbot_push_cue", the slots plus the
// push cue from its grippers' proximity sensors (user/behaviors/handbot_push_cue.h).
//
// Devices: leds (actuator); handbot_gripper_proximity (sensor, for the push cue).
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/robots/handbot/ci_handbot_state.h"
#include "user/behaviors/handbot_push_cue.h"
#include "user/behaviors/handbot_slots.h"

namespace swarmanoid::user {

class HandBotPhatBot : public CCI_BehaviorController<CCI_HandBotState> {
 public:
  static std::vector<ParameterSpec> DeclaredParameters() {
    std::vector<ParameterSpec> specs = {
        {kRootBehaviorAttribute, "string", "handbot_slots", "", "handbot_slots or handbot_push_cue"}};
    AppendParameters(specs, behaviors::HandBotPushCue().Parameters());
    return specs;
  }

 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<behaviors::HandBotSlots>();
  }
};

}  // namespace swarmanoid::user
