// CCI_Behavior, CCI_SequenceBehavior, BehaviorRegistry (behaviors as plugins) and
// CCI_BehaviorController, with hand-made behaviors, devices and registries.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <functional>
#include <set>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/behavioral_toolkit/ci_behavior_registry.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "common/behavioral_toolkit/ci_sequence_behavior.h"
#include "common/configuration/config_node.h"
#include "unit/footbot_rig.h"

using namespace swarmanoid;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::Equals;

namespace {

using Behavior = CCI_Behavior<CCI_FootBotState>;

// Drives both wheels at gain × the front-left proximity reading.
class ProportionalToProximity : public Behavior {
 public:
  ProportionalToProximity() : Behavior("proportional") {}
  void Init(const ConfigNode& params) override { gain_ = params.Get<double>("proportional_gain", 1.0); }
  void Step(CCI_FootBotState& state) override {
    const double v = gain_ * state.GetProximityReadings()[0].value;
    state.SetWheelsVelocity(v, v);
    ++steps;
  }
  void Reset() override { steps = 0; }
  std::vector<ParameterSpec> Parameters() const override {
    return {{"proportional_gain", "double", "1", "cm/s", "wheel speed per unit of reading"}};
  }
  int steps = 0;

 private:
  double gain_ = 1.0;
};

class WritesWheelsAndLED : public Behavior {
 public:
  WritesWheelsAndLED() : Behavior("wheels_and_led") {}
  void Step(CCI_FootBotState& state) override {
    state.SetWheelsVelocity(1, 1);
    state.SetLEDColor(0, Color::Green());
  }
};

class WritesWheelsOnly : public Behavior {
 public:
  WritesWheelsOnly() : Behavior("wheels_only") {}
  void Step(CCI_FootBotState& state) override { state.SetWheelsVelocity(-3, 3); }
};

class Thrower : public Behavior {
 public:
  Thrower() : Behavior("thrower") {}
  void Step(CCI_FootBotState& state) override { state.GetOmnidirectionalCameraBlobs(); }
};

// Registers T as behavior `name` of its state, as SWARMANOID_REGISTER_BEHAVIOR does, made by
// `make` (default: T's default constructor).
template <typename T>
void AddBehavior(PluginRegistry& registry, const std::string& name,
                 std::function<std::unique_ptr<CCI_Behavior<BehaviorState<T>>>()> make = {}) {
  if constexpr (std::is_default_constructible_v<T>)
    if (!make) make = [] { return std::make_unique<T>(); };
  registry.Add(detail::BehaviorInfo<T>({.name = name, .short_description = "test"}), [make] {
    return std::unique_ptr<Plugin>(std::make_unique<detail::BehaviorBox<BehaviorState<T>>>(make()));
  });
}

// The behaviors the controllers below may name.
const PluginRegistry& TestBehaviors() {
  static const PluginRegistry registry = [] {
    PluginRegistry r;
    AddBehavior<ProportionalToProximity>(r, "proportional");
    AddBehavior<Thrower>(r, "thrower");
    AddBehavior<CCI_SequenceBehavior<CCI_FootBotState>>(r, "sequence", [] {
      auto seq = std::make_unique<CCI_SequenceBehavior<CCI_FootBotState>>("sequence");
      seq->Add(std::make_unique<WritesWheelsAndLED>());
      seq->Add(std::make_unique<Thrower>());
      return std::unique_ptr<Behavior>(std::move(seq));
    });
    return r;
  }();
  return registry;
}

// A foot-bot rig whose controllers see TestBehaviors().
struct Rig : testing::FootBotRig {
  explicit Rig(std::set<std::string> without = {}) : FootBotRig(std::move(without)) { plugins = &TestBehaviors(); }
};

class TestBehaviorController : public CCI_BehaviorController<CCI_FootBotState> {
 public:
  bool has_default = true;

 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode& params) override {
    if (!has_default) return CCI_BehaviorController::CreateRootBehavior(params);
    return std::make_unique<WritesWheelsOnly>();
  }
  std::vector<ParameterSpec> ControllerParameters() const override {
    return {{"verbose", "bool", "false", "", "log more"}};
  }
};

// A machine that starts calm and flips between calm and busy at each step.
class Moody : public Behavior {
 public:
  explicit Moody(std::string name) : Behavior(std::move(name)) {
    AddState(0, "calm").AddTransition("flip", 1);
    AddState(1, "busy").AddTransition("flip", 0);
    SetStartState(0);
  }
  void Step(CCI_FootBotState& state) override {
    Bind(state);
    Input("flip");
  }
};

// A sequence (no states of its own) of two machines around a behavior without states.
class MoodyController : public CCI_BehaviorController<CCI_FootBotState> {
 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    auto seq = std::make_unique<CCI_SequenceBehavior<CCI_FootBotState>>("sequence");
    seq->Add(std::make_unique<Moody>("mood"));
    seq->Add(std::make_unique<WritesWheelsOnly>());
    seq->Add(std::make_unique<Moody>("gait"));
    return seq;
  }
};

std::vector<std::string> StatesOf(const CCI_Controller& controller) {
  std::vector<CCI_Controller::MachineState> states;
  controller.CurrentStates(states);
  std::vector<std::string> out;
  for (const auto& s : states) out.push_back(s.machine + ":" + s.state);
  return out;
}

ConfigDocument Params(const std::string& attributes) {
  return ConfigDocument::Parse("<controller>\n  <params " + attributes + " />\n</controller>",
                               "test.argos");
}

}  // namespace

TEST_CASE("sequence: a later behavior overrides an earlier one only where it writes", "[behavior]") {
  Rig rig;
  CCI_FootBotState state = rig.MakeState();
  CCI_SequenceBehavior<CCI_FootBotState> seq("seq");
  seq.Add(std::make_unique<WritesWheelsAndLED>());
  seq.Add(std::make_unique<WritesWheelsOnly>());
  CHECK(seq.NumChildren() == 2);
  state.ReadState();
  seq.Step(state);
  state.ApplyState();
  CHECK(rig.wheels.LeftVelocity() == -3);  // the later one's wheels
  CHECK(rig.wheels.RightVelocity() == 3);
  CHECK(rig.leds.Colors()[0] == Color::Green());  // the earlier one's LED survives
}

TEST_CASE("behavior registry: refuses taken names, suggests near misses", "[behavior]") {
  PluginRegistry registry;
  registry.SetCurrentLibrary("libone.so");
  AddBehavior<WritesWheelsOnly>(registry, "wheels_only");
  registry.SetCurrentLibrary("libtwo.so");
  CHECK_THROWS_WITH(AddBehavior<WritesWheelsOnly>(registry, "wheels_only"),
                    Equals("cannot register behavior 'wheels_only' (for CCI_FootBotState) from libtwo.so: the "
                           "name is already taken by libone.so"));
  const BehaviorRegistry<CCI_FootBotState> behaviors(registry);
  auto made = behaviors.Create("wheels_only");
  CHECK(made->Name() == "wheels_only");
  CHECK(made->Plugins() == &registry);  // it finds sub-behaviors where it was found
  CHECK_THROWS_WITH(behaviors.Create("wheel_only"),
                    Equals("unknown behavior 'wheel_only'; did you mean 'wheels_only'? (known: wheels_only)"));
  CHECK(registry.Find("behavior", "wheels_only", "CCI_FootBotState")->info.parameters.empty());
}

namespace {
// Another robot's state (any CCI_RobotState will do), and a behavior for it.
class OtherRobotState : public CCI_RobotState {
 public:
  void ReadState() override {}
  void ApplyState() override {}
};
class OtherState : public CCI_RobotState {
 public:
  void ReadState() override {}
  void ApplyState() override {}
};
class OtherWheelsOnly : public CCI_Behavior<OtherRobotState> {
 public:
  OtherWheelsOnly() : CCI_Behavior("wheels_only") {}
  void Step(OtherRobotState&) override {}
  std::vector<ParameterSpec> Parameters() const override { return {{"wheels_only_x", "double", "1", "m", "doc"}}; }
};
}  // namespace

TEST_CASE("behavior registry: a kind per robot state; declared parameters recorded", "[behavior]") {
  PluginRegistry registry;
  AddBehavior<WritesWheelsOnly>(registry, "wheels_only");
  AddBehavior<OtherWheelsOnly>(registry, "wheels_only");  // the same name for another state
  CHECK(RobotStateName<OtherRobotState>() == "OtherRobotState");
  CHECK(RobotStateName<CCI_FootBotState>() == "CCI_FootBotState");
  const auto* other = registry.Find("behavior", "wheels_only", "OtherRobotState");
  REQUIRE(other != nullptr);
  CHECK(other->info.robot_state == "OtherRobotState");
  REQUIRE(other->info.parameters.size() == 1);  // from the behavior's own Parameters()
  CHECK(other->info.parameters[0].name == "wheels_only_x");
  CHECK(BehaviorRegistry<OtherRobotState>(registry).Create("wheels_only")->Parameters().size() == 1);
  CHECK(BehaviorRegistry<CCI_FootBotState>(registry).Names() == std::vector<std::string>{"wheels_only"});
  CHECK_THROWS_WITH(BehaviorRegistry<OtherState>(registry).Create("wheels_only"),
                    Equals("unknown behavior 'wheels_only' (no behaviors for the OtherState are registered)"));
}

TEST_CASE("behavior controller: control step is read, step, apply", "[behavior_controller]") {
  Rig rig;
  TestBehaviorController controller;
  rig.WireInto(controller);
  auto doc = Params("root_behavior=\"proportional\" proportional_gain=\"10\"");
  controller.Init(doc.Root().RequiredChild("params"));
  CHECK(controller.Root().Name() == "proportional");

  rig.proximity.Set()[0].value = 0.5;
  controller.ControlStep();
  CHECK(rig.wheels.LeftVelocity() == 5.0);  // the reading of this tick, times the XML's gain
  rig.proximity.Set()[0].value = 0.25;
  controller.ControlStep();
  CHECK(rig.wheels.RightVelocity() == 2.5);
  auto& root = static_cast<ProportionalToProximity&>(controller.Root());
  CHECK(root.steps == 2);
  controller.Reset();
  CHECK(root.steps == 0);
}

TEST_CASE("behavior controller: the controller's own choice when <params> names none",
          "[behavior_controller]") {
  Rig rig;
  TestBehaviorController controller;
  rig.WireInto(controller);
  auto doc = Params("verbose=\"true\"");
  controller.Init(doc.Root().RequiredChild("params"));
  CHECK(controller.Root().Name() == "wheels_only");
  controller.ControlStep();
  CHECK(rig.wheels.LeftVelocity() == -3);

  TestBehaviorController no_default;
  no_default.has_default = false;
  rig.WireInto(no_default);
  CHECK_THROWS_WITH(no_default.Init(doc.Root().RequiredChild("params")),
                    ContainsSubstring("test.argos:2: <params>: this controller has no default behavior: "
                                      "set <params root_behavior=\"...\"> to one of: proportional "
                                      "sequence thrower"));
}

TEST_CASE("behavior controller: XML errors name the line and the near miss", "[behavior_controller]") {
  Rig rig;
  TestBehaviorController controller;
  rig.WireInto(controller);
  auto unknown_behavior = Params("root_behavior=\"proportionel\"");
  CHECK_THROWS_WITH(controller.Init(unknown_behavior.Root().RequiredChild("params")),
                    Equals("test.argos:2: <params> attribute 'root_behavior': unknown behavior "
                           "'proportionel'; did you mean 'proportional'? (known: proportional "
                           "sequence thrower)"));

  TestBehaviorController controller2;
  rig.WireInto(controller2);
  auto typo = Params("root_behavior=\"proportional\" proportional_gian=\"2\"");
  CHECK_THROWS_WITH(controller2.Init(typo.Root().RequiredChild("params")),
                    Equals("test.argos:2: <params> attribute 'proportional_gian': unknown attribute; "
                           "did you mean 'proportional_gain'?"));

  TestBehaviorController controller3;
  rig.WireInto(controller3);
  auto bad_value = Params("root_behavior=\"proportional\" proportional_gain=\"fast\"");
  CHECK_THROWS_WITH(controller3.Init(bad_value.Root().RequiredChild("params")),
                    ContainsSubstring("behavior proportional: test.argos:2: <params> attribute "
                                      "'proportional_gain': expected a finite number, found \"fast\""));
}

TEST_CASE("behavior controller: behavior errors carry the behavior chain", "[behavior_controller]") {
  Rig rig({"colored_blob_omnidirectional_camera"});
  TestBehaviorController controller;
  rig.WireInto(controller);
  auto doc = Params("root_behavior=\"sequence\"");
  controller.Init(doc.Root().RequiredChild("params"));
  try {
    controller.ControlStep();
    FAIL("expected an error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Equals("behavior sequence: behavior thrower: the foot-bot state has no "
                                "'colored_blob_omnidirectional_camera': add it to the controller's "
                                "<sensors>"));
  }
}

TEST_CASE("behavior controller: stepping before Init is our bug", "[behavior_controller]") {
  TestBehaviorController controller;
  CHECK_THROWS_AS(controller.ControlStep(), LogicError);
}

TEST_CASE("behavior controller: reports the current state of every machine in its behaviors", "[behavior_controller]") {
  Rig rig;
  MoodyController controller;
  rig.WireInto(controller);
  auto doc = Params("");
  controller.Init(doc.Root().RequiredChild("params"));
  // Before any step: the start states, which no transition has reported.
  CHECK(StatesOf(controller) == std::vector<std::string>{"mood:calm", "gait:calm"});
  CHECK(controller.StateChanges().empty());
  controller.ControlStep();
  CHECK(StatesOf(controller) == std::vector<std::string>{"mood:busy", "gait:busy"});
  CHECK(controller.StateChanges().size() == 2);
  controller.Reset();
  CHECK(StatesOf(controller) == std::vector<std::string>{"mood:calm", "gait:calm"});

  // A root without states reports none.
  TestBehaviorController stateless;
  rig.WireInto(stateless);
  stateless.Init(doc.Root().RequiredChild("params"));
  CHECK(StatesOf(stateless).empty());
}
