#pragma once
// FollowLEDChain: follow a chain of coloured LEDs, white, then green, then cyan, then white
// again (thesis §4.2.2: next(white) = green, next(green) = cyan, next(cyan) = white).
//
//   state ──copy──> go_to_led_white ─┐
//         ──copy──> go_to_led_green ─┼─> combiner: the current colour's copy goes back
//         ──copy──> go_to_led_cyan  ─┘   (OverrideDesires); its blob closer than `threshold`
//                                        advances the chain (white → green → cyan → white ...)
//
// The three go-to-LED behaviors are stepped in parallel, each on a private copy of the state, so
// that all keep their filters up to date; only the current one's desires reach the robot. The
// chain has no end: a robot that reaches cyan heads for white again.
//
// Parameters: follow_led_chain_threshold (m), and the go_to_led_* parameters (camera, speed,
// alpha, window), shared by the three; their colours are fixed.
#include <array>
#include <memory>

#include "common/behavioral_toolkit/fsm.h"
#include "user/behaviors/footbot_behavior.h"
#include "user/behaviors/go_to_led.h"

namespace swarmanoid::behaviors {

class FollowLEDChain : public PrefixedBehavior {
 public:
  enum Link : int { kWhite = 0, kGreen = 1, kCyan = 2 };
  static constexpr std::size_t kNumLinks = 3;
  static constexpr std::array<Color, kNumLinks> kColors = {Color::White(), Color::Green(),
                                                           Color::Cyan()};

  FollowLEDChain();

  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  void Reset() override;
  void Destroy() override;
  std::vector<ParameterSpec> Parameters() const override;

  void SetThreshold(double threshold_m) { threshold_m_ = threshold_m; }
  double Threshold() const { return threshold_m_; }  // metres
  Link CurrentLink() const { return static_cast<Link>(GetStateID()); }
  // link ("white", "green", "cyan"), state_id.
  void Report(BehaviorReport& report) const override;
  GoToLED& LinkBehavior(std::size_t i) { return *links_.at(i); }

 private:
  std::array<std::unique_ptr<GoToLED>, kNumLinks> links_;
  // The parallel behaviors' private states (members: no stack churn of ~9 kB each per tick).
  std::array<CCI_FootBotState, kNumLinks> copies_;
  double threshold_m_ = 0.2;
};

}  // namespace swarmanoid::behaviors
