#include "user/behaviors/follow_led_chain.h"

namespace swarmanoid::behaviors {

FollowLEDChain::FollowLEDChain() : PrefixedBehavior("follow_led_chain", "follow_led_chain") {
  constexpr const char* kNames[kNumLinks] = {"white", "green", "cyan"};
  for (std::size_t i = 0; i < kNumLinks; ++i)
    links_[i] = std::make_unique<GoToLED>("go_to_led", kColors[i], std::string("go_to_led_") + kNames[i]);
  AddState(kWhite, "white").AddTransition("reached", kGreen);
  AddState(kGreen, "green").AddTransition("reached", kCyan);
  AddState(kCyan, "cyan").AddTransition("reached", kWhite);
  SetStartState(kWhite);
}

void FollowLEDChain::Init(const ConfigNode& params) {
  threshold_m_ = params.GetInRange(Key("threshold"), 0.2, 0.0, 1000.0);
  for (auto& link : links_) InitChild(*link, params);
}

void FollowLEDChain::Step(CCI_FootBotState& state) {
  Bind(state);
  try {
    // Parallel: every link sees the same snapshot, none sees another's desires.
    for (std::size_t i = 0; i < kNumLinks; ++i) {
      copies_[i] = state;
      StepChild(*links_[i], copies_[i]);
    }
    // Combiner: the current link's desires go back; reaching its LED advances the chain.
    const int current = GetStateID();
    state.OverrideDesires(copies_[current]);
    const GoToLED& link = *links_[current];
    if (link.BlobSeen() && link.BlobDistance() < threshold_m_) Input("reached");
  } catch (...) {
    RethrowWithContext("state " + GetStateName());
  }
}

void FollowLEDChain::Reset() {
  FSM::Reset();
  for (auto& link : links_) link->Reset();
}

void FollowLEDChain::Destroy() {
  for (auto& link : links_) link->Destroy();
}

std::vector<ParameterSpec> FollowLEDChain::Parameters() const {
  std::vector<ParameterSpec> specs = {
      Spec("threshold", "double", "0.2", "m", "distance to the current LED at which the chain advances")};
  for (const auto& link : links_) AppendParameters(specs, link->Parameters());
  return specs;
}

void FollowLEDChain::Report(BehaviorReport& report) const {
  static const char* kLinks[] = {"white", "green", "cyan"};
  report.Set("link", std::string(kLinks[CurrentLink()]));
  report.Set("state_id", static_cast<std::int64_t>(GetStateID()));
}

}  // namespace swarmanoid::behaviors
