// Assemble and move: the top behavior, and the phat-bot controllers built on it.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "unit/footbot_rig.h"
#include "unit/handbot_rig.h"
#include "unit/repository_plugins.h"
#include "user/behaviors/assemble_and_move.h"
#include "user/controllers/phatbot/footbot_phatbot.h"
#include "user/controllers/phatbot/handbot_phatbot.h"

using namespace swarmanoid;
using namespace swarmanoid::behaviors;
using Catch::Matchers::ContainsSubstring;
using phatbot::Role;

TEST_CASE("assemble and move: assemble, wait gripped, then move with the role of the slot",
          "[phatbot][assemble_and_move]") {
  testing::FootBotRig rig;
  rig.omni_camera.Enable();
  CCI_FootBotState state = rig.MakeState();
  AssembleAndMove top;
  auto doc = ConfigDocument::Parse(
      "<params assemble_and_move_strategy=\"pull\" assemble_and_move_wait_ticks=\"2\"/>", "t");
  top.Init(doc.Root());
  CHECK(top.Strategy() == PushPull::Mode::kPull);
  std::uint64_t tick = 0;
  auto step = [&] {
    rig.controller.SetTick(tick++);
    state.ReadState();
    top.Step(state);
  };
  rig.omni_camera.Set() = {{Color::Violet(), math::Radians(0.0), 0.1}};
  step();  // explore -> approach, lock
  CHECK(top.GetAssemble().State() == Assemble::kApproach);
  rig.gripper_sensor.Set().gripping = true;
  step();  // gripped
  CHECK(top.GetAssemble().State() == Assemble::kGripped);
  CHECK(top.State() == AssembleAndMove::kAssemble);
  step();
  CHECK(top.State() == AssembleAndMove::kAssemble);
  step();  // gripped for 2 ticks: move
  CHECK(top.State() == AssembleAndMove::kMove);
  CHECK(top.Mover().GetMode() == PushPull::Mode::kPull);
  CHECK(top.Mover().GetRole() == Role::kRight);
  // Now the mover drives: a light on the right robot's left (sensor 5), pulled with reverse.
  for (auto& r : rig.light.Set()) r.value = 0.0;
  rig.light.Set()[5].value = 0.5;
  step();
  CHECK(top.Mover().State() == PushPull::kPhototaxis);
  REQUIRE(state.GetDesiredWheels().has_value());
  CHECK(state.GetDesiredGripper()->lock);
  std::vector<std::string> machines;
  for (const auto& c : rig.controller.StateChanges()) machines.push_back(c.machine + ":" + c.label);
  CHECK(machines == std::vector<std::string>{"assemble:slot_seen", "assemble:grip_right", "assemble_and_move:assembled"});
}

TEST_CASE("assemble and move: bad strategies and a fixed role are refused", "[phatbot][assemble_and_move]") {
  AssembleAndMove top;
  auto doc = ConfigDocument::Parse("<params assemble_and_move_strategy=\"shove\"/>", "t");
  CHECK_THROWS_WITH(top.Init(doc.Root()), ContainsSubstring("expected push or pull, found \"shove\""));
  AssembleAndMove other;
  auto role = ConfigDocument::Parse("<params phatbot_role=\"left\"/>", "t");
  CHECK_THROWS_WITH(other.Init(role.Root()), ContainsSubstring("phatbot_role"));
}

TEST_CASE("phat-bot controllers: the default roots, root_behavior, and unknown attributes",
          "[phatbot][assemble_and_move]") {
  testing::FootBotRig rig;
  rig.plugins = &testing::RepositoryPlugins();  // root_behavior finds the repository's behaviors
  user::FootBotPhatBot footbot;
  rig.WireInto(footbot);
  auto doc = ConfigDocument::Parse("<c>\n<params assemble_and_move_strategy=\"push\" phatbot_speed=\"5\"/>\n</c>", "fb.xml");
  footbot.Init(doc.Root().RequiredChild("params"));
  CHECK(footbot.Root().Name() == "assemble_and_move");
  footbot.ControlStep();  // exploring: the random walk drives

  user::FootBotPhatBot assemble_only;
  rig.WireInto(assemble_only);
  auto root = ConfigDocument::Parse("<c>\n<params root_behavior=\"assemble\"/>\n</c>", "fb.xml");
  assemble_only.Init(root.Root().RequiredChild("params"));
  CHECK(assemble_only.Root().Name() == "assemble");

  user::FootBotPhatBot typo;
  rig.WireInto(typo);
  auto bad = ConfigDocument::Parse("<c>\n<params phatbot_sped=\"5\"/>\n</c>", "fb.xml");
  CHECK_THROWS_WITH(typo.Init(bad.Root().RequiredChild("params")),
                    ContainsSubstring("fb.xml:2") && ContainsSubstring("did you mean 'phatbot_speed'"));

  testing::HandBotRig hrig;
  user::HandBotPhatBot handbot;
  CCI_Controller::Wiring w;
  w.id = "hb0";
  w.plugins = &testing::RepositoryPlugins();
  w.sensors = {{"handbot_gripper_proximity", &hrig.proximity}};
  w.actuators = {{"leds", &hrig.leds}, {"handbot_arms", &hrig.arms}};
  handbot.Wire(std::move(w));
  auto hdoc = ConfigDocument::Parse("<c>\n<params root_behavior=\"handbot_push_cue\"/>\n</c>", "hb.xml");
  handbot.Init(hdoc.Root().RequiredChild("params"));
  handbot.ControlStep();
  CHECK(hrig.leds.Colors()[5] == Color::Green());
  CHECK(hrig.leds.Colors()[11] == Color::Red());
}
