// FSM transitions (a foreign label does nothing, as in FSMPP), their record, and the
// response-threshold helpers.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>

#include "common/robots/footbot/ci_footbot_state.h"
#include "common/behavioral_toolkit/fsm.h"
#include "common/logging/log.h"
#include "unit/footbot_rig.h"

using namespace swarmanoid;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;

namespace {
enum StateId { kSearch = 10, kApproach = 20, kGrip = 30 };

FSM MakeMachine() {
  FSM fsm("assemble");
  fsm.AddState(kSearch, "search").AddTransition("seen", kApproach);
  fsm.AddState(kApproach, "approach").AddTransition("lost", kSearch).AddTransition("touch", kGrip);
  fsm.AddState(kGrip, "grip");
  fsm.AddTransition(kGrip, "drop", kSearch);
  fsm.SetStartState(kSearch);
  return fsm;
}
}  // namespace

TEST_CASE("FSM: labelled transitions, empty label stays", "[fsm]") {
  FSM fsm = MakeMachine();
  CHECK(fsm.GetStateID() == kSearch);
  CHECK(fsm.GetStateName() == "search");
  CHECK_FALSE(fsm.Input(""));
  CHECK(fsm.GetStateID() == kSearch);
  CHECK(fsm.Input("seen"));
  CHECK(fsm.GetStateID() == kApproach);
  CHECK(fsm.Input("touch"));
  CHECK(fsm.GetStateName() == "grip");
  CHECK(fsm.Input("drop"));
  CHECK(fsm.GetStateID() == kSearch);
  fsm.Input("seen");
  fsm.Reset();
  CHECK(fsm.GetStateID() == kSearch);
}

TEST_CASE("FSM: a label the current state has no transition for does nothing (FSMPP)", "[fsm]") {
  FSM fsm = MakeMachine();
  // "touch" is approach's label, not search's: an event that does not concern this state.
  CHECK_FALSE(fsm.Input("touch"));
  CHECK(fsm.GetStateID() == kSearch);
  CHECK_FALSE(fsm.Input("no such label anywhere"));
  CHECK(fsm.GetStateID() == kSearch);
  CHECK(fsm.Input("seen"));
  CHECK_FALSE(fsm.Input("seen"));  // approach has no "seen"
  CHECK(fsm.GetStateID() == kApproach);
}

TEST_CASE("FSM: strict mode warns about a foreign label once per state and label", "[fsm]") {
  std::vector<std::string> warnings;
  Log::SetSink([&](LogLevel level, const std::string& line) {
    if (level == LogLevel::kWarning) warnings.push_back(line);
  });
  FSM fsm = MakeMachine();
  fsm.Input("touch");  // not strict: silent
  CHECK(warnings.empty());
  fsm.SetStrict(true);
  for (int i = 0; i < 3; ++i) CHECK_FALSE(fsm.Input("touch"));
  fsm.Input("drop");
  fsm.Input("seen");
  fsm.Input("seen");  // approach: a new (state, label)
  fsm.Input("seen");
  Log::SetSink({});
  REQUIRE(warnings.size() == 3);
  CHECK_THAT(warnings[0], ContainsSubstring("FSM assemble: state 'search' has no transition 'touch' (it has: seen); ignored"));
  CHECK_THAT(warnings[1], ContainsSubstring("state 'search' has no transition 'drop'"));
  CHECK_THAT(warnings[2], ContainsSubstring("state 'approach' has no transition 'seen' (it has: lost touch)"));
  CHECK(fsm.GetStateID() == kApproach);
}

TEST_CASE("FSM: errors name the machine, the state and the label", "[fsm]") {
  FSM fsm = MakeMachine();
  CHECK_THROWS_WITH(fsm.AddState(kGrip, "again"), ContainsSubstring("state id 30 is taken by 'grip'"));
  CHECK_THROWS_WITH(fsm.AddState(99, "grip"), ContainsSubstring("state name 'grip' is taken"));
  CHECK_THROWS_WITH(fsm.GetState(kSearch).AddTransition("seen", kGrip),
                    ContainsSubstring("already has a transition labelled 'seen'"));

  FSM dangling("m");
  dangling.AddState(1, "one").AddTransition("go", 2);
  CHECK_THROWS_WITH(dangling.SetStartState(1), ContainsSubstring("leads to unknown state id 2"));
  FSM unstarted("u");
  unstarted.AddState(1, "one");
  CHECK_FALSE(unstarted.HasStates());
  CHECK_THROWS_AS(unstarted.GetStateID(), LogicError);
  CHECK_THROWS_WITH(unstarted.GetStateID(), ContainsSubstring("FSM u: it has no states"));
}

TEST_CASE("FSM: transitions are recorded with tick, machine, from, to and label", "[fsm]") {
  std::vector<CCI_Controller::StateChange> sink;
  FSM fsm = MakeMachine();
  fsm.SetTrace(&sink);
  fsm.SetTick(5);
  fsm.Input("seen");
  fsm.Input("");  // staying is not a change
  fsm.SetTick(8);
  fsm.Input("lost");
  REQUIRE(sink.size() == 2);
  CHECK(sink[0].tick == 5);
  CHECK(sink[0].machine == "assemble");
  CHECK(sink[0].from == "search");
  CHECK(sink[0].to == "approach");
  CHECK(sink[0].label == "seen");
  CHECK(sink[1].tick == 8);
  CHECK(sink[1].to == "search");

  // Bound to a robot state: the controller's StateChanges() and the state's tick.
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  rig.controller.SetTick(42);
  state.ReadState();
  fsm.Bind(state);
  fsm.Input("seen");
  REQUIRE(rig.controller.StateChanges().size() == 1);
  CHECK(rig.controller.StateChanges()[0].tick == 42);
  CHECK(rig.controller.StateChanges()[0].to == "approach");
}

TEST_CASE("response threshold, the thesis's form: P = N / (N + k^beta)", "[fsm][response_threshold]") {
  // N the threshold, beta the sensitivity, k the stimulus (thesis §3.2.3).
  const ResponseThreshold rt{9.0, 2.0};
  CHECK(rt.Probability(3.0) == 0.5);  // k^beta = N
  CHECK(rt.Probability(0.0) == 1.0);  // no stimulus
  CHECK_THAT(rt.Probability(6.0), WithinAbs(9.0 / 45.0, 1e-15));
  CHECK(rt.Probability(6.0) < rt.Probability(5.0));  // it falls as the stimulus grows
  CHECK_THAT((ResponseThreshold{1.0, 3.0}.Probability(2.0)), WithinAbs(1.0 / 9.0, 1e-15));
  CHECK(ResponseThreshold{0.0, 2.0}.Probability(0.0) == 0.0);  // N = 0: never
  CHECK(ResponseThreshold{0.0, 2.0}.Probability(4.0) == 0.0);
  CHECK_THAT((ResponseThreshold{3.0, 0.0}.Probability(7.0)), WithinAbs(0.75, 1e-15));  // k^0 = 1
  CHECK_THROWS_WITH(rt.Probability(-1.0), ContainsSubstring("the stimulus k must be finite and >= 0"));
  CHECK_THROWS_WITH((ResponseThreshold{NAN, 1.0}.Probability(1.0)), ContainsSubstring("the threshold N"));
  CHECK_THROWS_WITH((ResponseThreshold{1.0, -1.0}.Probability(1.0)), ContainsSubstring("the sensitivity beta"));
}

TEST_CASE("response threshold, Bonabeau's form: T = s^n / (s^n + theta^n)", "[fsm][response_threshold]") {
  const BonabeauThreshold bt{2.0, 2.0};
  CHECK(bt.Probability(2.0) == 0.5);  // s = theta
  CHECK(bt.Probability(0.0) == 0.0);  // no stimulus, no response
  CHECK_THAT(bt.Probability(4.0), WithinAbs(16.0 / 20.0, 1e-15));
  CHECK(bt.Probability(5.0) > bt.Probability(4.0));  // it grows with the stimulus
  CHECK(BonabeauThreshold{0.0, 2.0}.Probability(0.0) == 0.0);  // 0 / 0
  CHECK(BonabeauThreshold{0.0, 2.0}.Probability(1.0) == 1.0);
  CHECK_THROWS_WITH(bt.Probability(INFINITY), ContainsSubstring("the stimulus s must be finite"));
  CHECK_THROWS_WITH((BonabeauThreshold{-1.0, 2.0}.Probability(1.0)), ContainsSubstring("the threshold theta"));
}

TEST_CASE("probabilistic transitions follow P statistically (fixed seed)", "[fsm]") {
  RandomStream random(2024, "fb0/controller");
  const double p = ResponseThreshold{2.0, 2.0}.Probability(2.0);  // 2 / (2 + 4) = 1/3
  REQUIRE_THAT(p, WithinAbs(1.0 / 3.0, 1e-15));
  constexpr int kTrials = 20000;
  int fired = 0;
  FSM fsm = MakeMachine();
  for (int i = 0; i < kTrials; ++i) {
    fsm.Reset();
    if (fsm.TryProbabilisticInput("seen", p, random)) {
      ++fired;
      CHECK(fsm.GetStateID() == kApproach);
    } else {
      CHECK(fsm.GetStateID() == kSearch);
    }
  }
  // Binomial: sd = sqrt(n p (1-p)) ~ 66.7; 5 sd around n p.
  CHECK(std::abs(fired - kTrials / 3.0) < 5 * std::sqrt(kTrials * p * (1 - p)));
  // The same seed gives the same count: the draw is deterministic.
  RandomStream again(2024, "fb0/controller");
  int fired_again = 0;
  for (int i = 0; i < kTrials; ++i) {
    fsm.Reset();
    fired_again += fsm.TryProbabilisticInput("seen", p, again) ? 1 : 0;
  }
  CHECK(fired_again == fired);

  // p = 0 never fires, p = 1 always; outside [0, 1] is an error.
  fsm.Reset();
  CHECK_FALSE(fsm.TryProbabilisticInput("seen", 0.0, random));
  CHECK(fsm.TryProbabilisticInput("seen", 1.0, random));
  CHECK_THROWS_AS(fsm.TryProbabilisticInput("lost", 1.5, random), InputError);
}
