#pragma once
// AssembleAndMove: the phat-bot's top behavior. Three levels of competence:
//
//   level 2   assemble_and_move      assemble ──assembled──> move
//                                       │                      │
//   level 1   assemble               explore / approach / gripped      push or pull (strategy)
//                                       │                      │
//   level 0   random_walk_avoidance (random_walk, obstacle_avoidance), go_to_led, go_to_light,
//             SetWheelsSpeedFromVector
//
// It assembles (Assemble); once gripped for `wait_ticks`, so that the others have time to take
// the other slots, it moves the phat-bot (PushPull in the chosen strategy) with the role it
// learnt from the slot's colour.
//
// Parameters: assemble_and_move_strategy (push | pull), assemble_and_move_wait_ticks (ticks,
// 100); those of assemble and of push/pull (phatbot_*, go_to_light_*).
#include <cstdint>
#include <memory>

#include "common/behavioral_toolkit/fsm.h"
#include "user/behaviors/assemble.h"
#include "user/behaviors/push_pull.h"

namespace swarmanoid::behaviors {

class AssembleAndMove : public PrefixedBehavior {
 public:
  enum StateId : int { kAssemble = 0, kMove = 1 };

  AssembleAndMove();

  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  void Reset() override;
  void Destroy() override;
  std::vector<ParameterSpec> Parameters() const override;
  // Its own, then assembling's and the mover's (the one its strategy steps).
  void Machines(std::vector<const FSM*>& out) const override {
    PrefixedBehavior::Machines(out);
    assemble_.Machines(out);
    (strategy_ == PushPull::Mode::kPush ? static_cast<const PushPull&>(push_) : pull_).Machines(out);
  }

  void SetStrategy(PushPull::Mode mode) { strategy_ = mode; }
  PushPull::Mode Strategy() const { return strategy_; }
  void SetWaitTicks(std::uint64_t ticks) { wait_ticks_ = ticks; }
  StateId State() const { return static_cast<StateId>(GetStateID()); }
  Assemble& GetAssemble() { return assemble_; }
  PushPull& Mover() {
    if (strategy_ == PushPull::Mode::kPush) return push_;
    return pull_;
  }

 private:
  Assemble assemble_;
  Push push_;
  Pull pull_;
  PushPull::Mode strategy_ = PushPull::Mode::kPush;
  std::uint64_t wait_ticks_ = 100;  // ticks
  std::uint64_t gripped_for_ = 0;   // ticks
};

}  // namespace swarmanoid::behaviors
