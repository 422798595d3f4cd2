// The thesis's FSM template behavior (Fig. 4.10, its machine in Fig. 4.11) and the combiner that
// queries its sub-behaviors' states (Fig. 4.12), written line for line with the toolkit: a
// behavior is an FSM, and one bidirectional transition function serves two states, so one of
// its labels is always foreign to the current state (and does nothing).
#include <catch2/catch_test_macros.hpp>

#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "unit/footbot_rig.h"

using namespace swarmanoid;

namespace {

// Fig. 4.10. The conditions the figure leaves as comments are flags the test sets.
class CBTFootbotSampleBehavior : public CCI_Behavior<CCI_FootBotState> {
 public:
  enum StateId : int { STATE_ONE = 1, STATE_TWO = 2, STATE_THREE = 3 };
  bool condition_x = false;   // "conditions met to change to STATE_TWO" (from one)
  bool condition_y1 = false;  // "conditions met to change to STATE_THREE"
  bool condition_y2 = false;  // "conditions met to change to STATE_TWO" (from three)

  CBTFootbotSampleBehavior() : CCI_Behavior("sample") {}

  void Init(const ConfigNode&) override {
    // Initializing the states
    AddState(STATE_ONE, "[STATE_ONE]");
    AddState(STATE_TWO, "[STATE_TWO]");
    AddState(STATE_THREE, "[STATE_THREE]");
    // Define all the transitions conditions
    AddTransition(STATE_ONE, "conditionX", STATE_TWO);
    AddTransition(STATE_TWO, "conditionY1", STATE_THREE);
    AddTransition(STATE_THREE, "conditionY2", STATE_TWO);
    // Set initial state
    SetStartState(STATE_ONE);
  }

  void Step(CCI_FootBotState& robot_state) override {
    Bind(robot_state);
    if (GetStateID() == STATE_ONE) {
      // Deal with STATE_ONE
      Input(TransitionOneToTwo(robot_state));
    } else if (GetStateID() == STATE_TWO) {
      // Deal with STATE_TWO
      Input(TransitionTwo2Three(robot_state));
    } else if (GetStateID() == STATE_THREE) {
      // Deal with STATE_THREE
      Input(TransitionTwo2Three(robot_state));
    }
  }

  std::string TransitionOneToTwo(CCI_FootBotState&) const {
    std::string result = "";
    if (condition_x) result = "conditionX";
    return result;
  }

  std::string TransitionTwo2Three(CCI_FootBotState&) const {
    std::string result = "";
    if (condition_y1)
      result = "conditionY1";
    else if (condition_y2)
      result = "conditionY2";
    return result;
  }
};

// Fig. 4.12: a combiner B3 asks its sub-behaviors B1 and B2 for their state, directly.
class B3 : public CCI_Behavior<CCI_FootBotState> {
 public:
  B3() : CCI_Behavior("b3") {}
  CBTFootbotSampleBehavior b1, b2;
  std::vector<std::string> log;
  void Init(const ConfigNode& params) override {
    b1.Init(params);
    b2.Init(params);
  }
  void Step(CCI_FootBotState& robot_state) override {
    b1.Step(robot_state);
    b2.Step(robot_state);
    CCI_Behavior<CCI_FootBotState>* m_pcB1 = &b1;
    CCI_Behavior<CCI_FootBotState>* m_pcB2 = &b2;
    if (m_pcB1->GetStateID() == CBTFootbotSampleBehavior::STATE_THREE) log.push_back("b1 in three");
    if (m_pcB2->GetStateID() == CBTFootbotSampleBehavior::STATE_TWO) log.push_back("b2 in two");
  }
};

}  // namespace

TEST_CASE("thesis Fig. 4.10: the template behavior, its bidirectional transition fed in two states",
          "[fsm][fig_4_10]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  CBTFootbotSampleBehavior b;
  b.Init(ConfigNode());
  auto step = [&](std::uint64_t tick) {
    rig.controller.SetTick(tick);
    state.ReadState();
    b.Step(state);
  };

  // A behavior is an FSM: it answers GetStateID() and GetStateName() itself.
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_ONE);
  CHECK(b.GetStateName() == "[STATE_ONE]");
  step(1);  // no condition: no event
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_ONE);

  // One to two.
  b.condition_x = true;
  step(2);
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_TWO);

  // In two, TransitionTwo2Three says "conditionY2": two has no such transition, nothing happens.
  b.condition_y2 = true;
  step(3);
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_TWO);

  // "conditionY1": to three. There, the same function keeps saying "conditionY1" (foreign to
  // three) while its conditions hold: it stays.
  b.condition_y1 = true;
  step(4);
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_THREE);
  step(5);
  step(6);
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_THREE);

  // "conditionY2" in three: back to two.
  b.condition_y1 = false;
  step(7);
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_TWO);

  // Only the real changes are recorded, with the behavior's name as the machine.
  const auto& changes = rig.controller.StateChanges();
  REQUIRE(changes.size() == 3);
  CHECK(changes[0].machine == "sample");
  CHECK(changes[0].tick == 2);
  CHECK(changes[0].label == "conditionX");
  CHECK(changes[1].tick == 4);
  CHECK(changes[1].to == "[STATE_THREE]");
  CHECK(changes[2].tick == 7);
  CHECK(changes[2].label == "conditionY2");

  // Reset: back to the start state.
  b.Reset();
  CHECK(b.GetStateID() == CBTFootbotSampleBehavior::STATE_ONE);
}

TEST_CASE("thesis Fig. 4.12: a combiner queries its sub-behaviors with GetStateID()", "[fsm][fig_4_10]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  B3 b3;
  b3.Init(ConfigNode());
  b3.b1.condition_x = b3.b1.condition_y1 = true;
  b3.b2.condition_x = true;
  state.ReadState();
  b3.Step(state);  // b1: one -> two, b2: one -> two
  CHECK(b3.log == std::vector<std::string>{"b2 in two"});
  state.ReadState();
  b3.Step(state);  // b1: two -> three
  CHECK(b3.log == std::vector<std::string>{"b2 in two", "b1 in three", "b2 in two"});
  // A behavior without states says so; asking its state is a logic error.
  struct Stateless : CCI_Behavior<CCI_FootBotState> {
    Stateless() : CCI_Behavior("stateless") {}
    void Step(CCI_FootBotState&) override {}
  } stateless;
  CHECK_FALSE(stateless.HasStates());
  CHECK(b3.b1.HasStates());
  CHECK_THROWS_AS(stateless.GetStateID(), LogicError);
}
