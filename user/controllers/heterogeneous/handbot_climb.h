#pragma once
// handbot_climb_controller — a hand-bot that climbs its rope to a height and stays there.
//
//   wait --(start_tick reached)--> launch --(magnet on the ceiling)--> climb
//   climb --(within tolerance of climb_height)--> hold      (hold: the winch stops; the hand-bot
//                                                           hangs; a drift restarts the climb)
//   hold --(release_after ticks, when > 0)--> released      (the magnet lets go: it falls back)
//
// It launches its rope, and once the magnet holds winds it at climb_speed, slowing down
// proportionally near the target (the height gained since the magnet caught, from its rope
// launcher sensor), so that it stops at climb_height without overshooting. The LED ring shows
// the phase (led_color while climbing, led_hold_color while holding).
//
// <params> climb_height (m, 0.5), climb_speed (m/s, 0.05), tolerance (m, 0.005), start_tick
// (ticks, 1), release_after (ticks, 0 = never), led_color (yellow), led_hold_color (green).
// Devices: handbot_rope_launcher (actuator and sensor), leds.
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/robots/handbot/ci_handbot_state.h"

namespace swarmanoid::user {

class ClimbRope : public CCI_Behavior<CCI_HandBotState> {
 public:
  enum class Phase { kWait, kLaunch, kClimb, kHold, kReleased };
  ClimbRope() : CCI_Behavior("climb_rope") {}

  void Init(const ConfigNode& params) override;
  void Step(CCI_HandBotState& state) override;
  std::vector<ParameterSpec> Parameters() const override;
  Phase GetPhase() const { return phase_; }

 private:
  void Enter(CCI_HandBotState& state, Phase next, const char* label);

  double height_m_ = 0.5, speed_m_s_ = 0.05, tolerance_m_ = 0.005;
  std::uint64_t start_tick_ = 1, release_after_ = 0, held_ = 0;
  Color climb_color_ = Color::Yellow(), hold_color_ = Color::Green();
  Phase phase_ = Phase::kWait;
};

class HandBotClimbController : public CCI_BehaviorController<CCI_HandBotState> {
 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<ClimbRope>();
  }
};

}  // namespace swarmanoid::user
