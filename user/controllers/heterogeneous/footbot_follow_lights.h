#pragma once
// footbot_follow_lights_controller — a foot-bot that follows a trail of lights on the ceiling.
//
// The trail is a sequence of colours (the eye-bots' bottom lights). The foot-bot looks up with
// its ceiling camera for the light of the colour it is after and drives towards the point under
// it; once within `reach` of that point it goes after the next colour of the sequence, and after
// the last one it stops there. While it sees none of its colour it waits for it to appear.
// Obstacle avoidance (the repository's, on the proximity ring) overrides the wheels near
// obstacles. The LED ring shows the colour it is after (white once done); each light reached is
// reported as a state change (machine follow_lights, from the colour reached to the next one).
//
// <params> follow_lights_colors="red;yellow;green" (the trail, in order), follow_lights_speed
// (cm/s, 10), follow_lights_reach (m, 0.15), plus the obstacle_avoidance_* parameters.
// Devices: differential_steering, leds, footbot_proximity, colored_blob_perspective_camera.
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "common/behavioral_toolkit/ci_sequence_behavior.h"
#include "user/behaviors/footbot_behavior.h"

namespace swarmanoid::user {

class FollowLights : public behaviors::PrefixedBehavior {
 public:
  FollowLights() : PrefixedBehavior("follow_lights", "follow_lights") {}
  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  std::vector<ParameterSpec> Parameters() const override;

  // The index of the colour it is after (== the trail's length once at its end).
  std::size_t Target() const { return target_; }
  bool Done() const { return target_ >= colors_.size(); }

 private:
  std::vector<Color> colors_;
  double speed_cm_s_ = 10.0;
  double reach_m_ = 0.15;
  std::size_t target_ = 0;
};

// Follow the lights, then obstacle avoidance, in sequence.
class FollowLightsAvoidance : public CCI_SequenceBehavior<CCI_FootBotState> {
 public:
  FollowLightsAvoidance();
  FollowLights& Follow() { return follow_; }

 private:
  FollowLights& follow_;
};

class FootBotFollowLightsController : public CCI_BehaviorController<CCI_FootBotState> {
 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<FollowLightsAvoidance>();
  }
};

}  // namespace swarmanoid::user
