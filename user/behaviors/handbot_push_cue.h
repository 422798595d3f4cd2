#pragma once
// HandBotPushCue: while foot-bots push the phat-bot, the hand-bot leads, and its grippers'
// proximity sensors see what the foot-bots behind it cannot (thesis §5.4.2): "if the hand-bot
// perceives something close to its left gripper, it turns white, whereas if it perceives an
// obstacle close to its right gripper it turns cyan". The colours are the foot-bots' own
// (phatbot_protocol.h: white = translate the phat-bot right, cyan = left), so their protocol
// takes the cue unchanged:
//
//   quiet ──left_gripper_sees──>  cue_right  (all LEDs white: translate right, away from it)
//   quiet ──right_gripper_sees──> cue_left   (all LEDs cyan: translate left)
//   cue_* ──the other gripper sees more──> the other cue
//   cue_* ──clear (nothing seen for hold_ticks)──> quiet
//
// The cue spreads both arms sideways (aperture 90 degrees by default), so that the grippers sit
// above the side robots and never stick out of the phat-bot. A gripper "sees" when one of its
// sensors reads more than `threshold`, except the three that look down steeper than 30 degrees
// (sensors 8, 9, 10): in this pose they see the side foot-bot under the gripper, a member of
// the phat-bot, as the foot-bots discard the section of their ring that faces the hand-bot.
// The others (ahead, behind, up, and 30 degrees above or below those) see only what is not
// the phat-bot:
//
//   the left gripper seen from the head, along its arm (the hand-bot's front to the right)
//
//                      3 (up)
//                2            4
//           1                       5
//   behind  0         ( o )         6  ahead
//          11                       7
//               10            8
//                      9 (down: 8, 9 and 10 see the side foot-bot, not considered)
//
// When both see, the stronger decides. In quiet the slot protocol (HandBotSlots) lights the
// ring.
//
// Parameters (prefix "handbot_push_cue"): threshold (proximity units, 0.05), hold_ticks
// (ticks, 5), aperture (degrees, 90); and those of handbot_slots. Devices: leds,
// handbot_gripper_proximity, handbot_arms.
#include <cstdint>

#include "user/behaviors/handbot_slots.h"

namespace swarmanoid::behaviors {

class HandBotPushCue : public HandBotBehavior {
 public:
  enum StateId : int { kQuiet = 0, kCueLeft = 1, kCueRight = 2 };

  HandBotPushCue();

  void Init(const ConfigNode& params) override;
  void Step(CCI_HandBotState& state) override;
  void Reset() override;
  std::vector<ParameterSpec> Parameters() const override;
  // Its own, then the slots' it steps.
  void Machines(std::vector<const FSM*>& out) const override {
    HandBotBehavior::Machines(out);
    slots_.Machines(out);
  }

  void SetThreshold(double threshold) { threshold_ = threshold; }
  void SetHoldTicks(std::uint64_t ticks) { hold_ticks_ = ticks; }
  void SetAperture(math::Radians aperture) { aperture_ = aperture; }
  HandBotSlots& Slots() { return slots_; }

 private:
  HandBotSlots slots_;
  double threshold_ = 0.05;
  std::uint64_t hold_ticks_ = 5;  // ticks
  math::Radians aperture_ = math::Radians(math::kPi / 2);  // rad, both arms
  std::uint64_t quiet_for_ = 0;   // ticks without a reading above threshold
};

}  // namespace swarmanoid::behaviors
