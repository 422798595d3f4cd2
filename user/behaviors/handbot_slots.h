#pragma once
// HandBotSlots: the hand-bot's side of the assembly protocol. It lights its 12 LEDs with three
// slots, blue (left), green (back) and violet (right), two LEDs each, and red everywhere else:
// two red LEDs on each side of the arms, so that nobody attaches too close to them, and one
// between neighbouring slots (layout in phatbot_protocol.h).
//
//   dark ──(tick >= start_tick)──> advertise
//
// dark: LEDs off (black); advertise: the slot layout, every tick.
//
// Parameters (prefix "handbot_slots"): start_tick (ticks, 0: from the first tick).
#include <cstdint>
#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/robots/handbot/ci_handbot_state.h"
#include "common/behavioral_toolkit/fsm.h"

namespace swarmanoid::behaviors {

using HandBotBehavior = CCI_Behavior<CCI_HandBotState>;

class HandBotSlots : public HandBotBehavior {
 public:
  enum StateId : int { kDark = 0, kAdvertise = 1 };

  HandBotSlots();

  void Init(const ConfigNode& params) override;
  void Step(CCI_HandBotState& state) override;
  void Reset() override { FSM::Reset(); }
  std::vector<ParameterSpec> Parameters() const override;

  void SetStartTick(std::uint64_t tick) { start_tick_ = tick; }

 private:
  std::uint64_t start_tick_ = 0;  // ticks
};

}  // namespace swarmanoid::behaviors
