// The viewer's frames: what a drawing draws becomes a look, shared by entities that look the
// same; frames carry only what changed; a frame read back is what was sent.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cstring>

#include "common/robots/handbot/ci_handbot_arms_actuator.h"
#include "integration/harness.h"
#include "simulator/entity.h"
#include "simulator/webview/frames.h"

namespace {

using namespace swarmanoid;
using Catch::Matchers::ContainsSubstring;

std::string ThreeFootBots() {
  testing::Experiment e;
  e.arena = R"(
    <foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb1"><body position="0.5,0,0" orientation="90,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb2"><body position="-0.5,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>)";
  return e.Text();
}

TEST_CASE("entities drawn alike share a look, defined once per client", "[webview]") {
  auto s = testing::Load(ThreeFootBots());
  webview::LookTable looks;
  webview::SnapshotMaker maker(*s, looks);
  const auto snapshot = maker.Make(1);
  REQUIRE(snapshot.poses.size() == 3);
  // The look is in the body frame: a turned foot-bot looks like the others.
  CHECK(snapshot.poses[0].look == snapshot.poses[1].look);
  CHECK(looks.Size() == 1);
  // The foot-bot's drawing: treels, base, LED module, turret... and its 12 LEDs.
  const std::string look = looks.Get(0);
  std::uint16_t solids;
  std::memcpy(&solids, look.data(), 2);
  CHECK(solids >= 12 + 4);
  CHECK(look.size() == 2 + solids * webview::kSolidBytes);
  CHECK(snapshot.poses[1].x_mm == 500);
  // 90 degrees about z: qz = qw = sqrt(1/2).
  CHECK(snapshot.poses[1].q[2] == 23170);
  CHECK(snapshot.poses[1].q[3] == 23170);

  webview::ClientView view;
  std::string out;
  CHECK(webview::EncodeFrame(snapshot, looks, view, false, out) == 3);
  auto frame = webview::DecodeFrame(out, 3);
  CHECK(frame.key);
  CHECK(frame.looks.size() == 1);
  CHECK(frame.entities[2].second == snapshot.poses[2]);
  CHECK(out.size() == 1 + 1 + 8 + 4 + (8 + look.size()) + 4 + 3 * webview::kEntityBytes);

  // The next tick, one robot moved: one entity, no look.
  s->Step();
  auto next = maker.Make(1);
  next.poses[0] = snapshot.poses[0];
  next.poses[2] = snapshot.poses[2];
  next.poses[1] = snapshot.poses[1];
  next.poses[1].x_mm += 7;
  out.clear();
  CHECK(webview::EncodeFrame(next, looks, view, false, out) == 1);
  frame = webview::DecodeFrame(out, 3);
  CHECK(!frame.key);
  CHECK(frame.looks.empty());
  REQUIRE(frame.entities.size() == 1);
  CHECK(frame.entities[0].first == 1);
  CHECK(frame.entities[0].second.x_mm == 507);
}

TEST_CASE("a lit LED is a new look, sent with the frame that needs it", "[webview]") {
  auto s = testing::Load(ThreeFootBots());
  webview::LookTable looks;
  webview::SnapshotMaker maker(*s, looks);
  webview::ClientView view;
  std::string out;
  webview::EncodeFrame(maker.Make(1), looks, view, false, out);
  s->GetSpace().Find("fb2")->leds->leds[3].color = Color::Red();
  out.clear();
  const auto snapshot = maker.Make(1);
  CHECK(snapshot.poses[2].look != snapshot.poses[0].look);
  CHECK(webview::EncodeFrame(snapshot, looks, view, false, out) == 1);
  const auto frame = webview::DecodeFrame(out, 3);
  REQUIRE(frame.looks.size() == 1);
  CHECK(frame.looks[0].first == snapshot.poses[2].look);
  // The red LED, glowing, is in it.
  CHECK(frame.looks[0].second.find(std::string("\x03\x01\xff\x00\x00\xff", 6)) != std::string::npos);
}

TEST_CASE("an entity is drawn again only when what its look is drawn from changed", "[webview]") {
  auto s = testing::Load(ThreeFootBots());
  webview::LookTable looks;
  webview::SnapshotMaker maker(*s, looks);
  maker.Make(1);
  // Three foot-bots drawn from the same parts: drawn once.
  CHECK(maker.Drawn() == 1);
  // Moving changes the pose, not the look: nothing is drawn.
  s->Step();
  s->Step();
  maker.Make(1);
  CHECK(maker.Drawn() == 1);
  // The look the maker keeps is the one a fresh drawing makes, whatever changed: the LED ring,
  // the turret, the beacon.
  auto same_as_fresh = [&](const webview::Snapshot& kept) {
    webview::LookTable fresh_looks;
    webview::SnapshotMaker fresh(*s, fresh_looks);
    const auto drawn = fresh.Make(1);
    for (std::size_t i = 0; i < kept.poses.size(); ++i)
      if (looks.Get(kept.poses[i].look) != fresh_looks.Get(drawn.poses[i].look)) return false;
    return true;
  };
  sim::Entity& fb1 = *s->GetSpace().Find("fb1");
  fb1.leds->leds[5].color = Color::Green();
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == 2);
  fb1.FindPart<sim::GripperMountPart>()->rotation = math::Radians(1.0);
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == 3);
  s->GetSpace().Find("fb2")->FindPart<sim::SingleLEDPart>()->color = Color::Blue();
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == 4);
  maker.Make(1);
  CHECK(maker.Drawn() == 4);
  // Back to a look drawn before: not drawn again.
  s->GetSpace().Find("fb2")->FindPart<sim::SingleLEDPart>()->color = Color::Black();
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == 4);
}

// A hand-bot (its arms moved by its actuator) and an eye-bot: their drawings report what they
// are drawn from, so that they too are drawn only when it changes, not every tick.
TEST_CASE("hand-bots and eye-bots are drawn again only when what their looks are drawn from changed", "[webview]") {
  testing::Experiment e;
  e.controllers = R"(<controllers>
    <test_chatty_controller id="hc" library="libtest_controllers"><actuators><handbot_arms/></actuators></test_chatty_controller>
    <test_chatty_controller id="ec" library="libtest_controllers"/></controllers>)";
  e.arena_attributes = R"(size="4,4,2" center="0,0,1")";
  e.arena = R"(<hand-bot id="hb0"><body position="0,0,0"/><controller config="hc"/></hand-bot>
    <eye-bot id="eb0"><body position="1,1,0"/><controller config="ec"/></eye-bot>)";
  e.engines = R"(<physics_engines><ode id="ode"><entities type="hand-bot"/></ode>
    <pointmass3d id="flight"><entities type="eye-bot"/></pointmass3d></physics_engines>)";
  auto s = testing::Load(e.Text());
  webview::LookTable looks;
  webview::SnapshotMaker maker(*s, looks);
  auto same_as_fresh = [&](const webview::Snapshot& kept) {
    webview::LookTable fresh_looks;
    webview::SnapshotMaker fresh(*s, fresh_looks);
    const auto drawn = fresh.Make(1);
    for (std::size_t i = 0; i < kept.poses.size(); ++i)
      if (looks.Get(kept.poses[i].look) != fresh_looks.Get(drawn.poses[i].look)) return false;
    return true;
  };
  maker.Make(1);
  CHECK(maker.Drawn() == 2);
  for (int i = 0; i < 3; ++i) s->Step();
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == 2);

  // The head turns and an arm opens (the actuator moves the joints a little each tick): drawn
  // while they move, then no more.
  auto& arms = s->GetSpace().Find("hb0")->controllable->Controller().GetActuator<CCI_HandBotArmsActuator>("handbot_arms");
  arms.SetHeadRotation(math::Radians(0.3));
  arms.SetArmsAperture(math::Radians(0.4), math::Radians(0));
  s->Step();
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == 3);
  for (int i = 0; i < 100; ++i) s->Step();
  CHECK(same_as_fresh(maker.Make(1)));
  const auto settled = maker.Drawn();
  for (int i = 0; i < 3; ++i) s->Step();
  maker.Make(1);
  CHECK(maker.Drawn() == settled);

  // The rope holds on the ceiling: its line is in the look.
  auto* tether = s->GetSpace().Find("hb0")->FindPart<sim::TetherPart>();
  REQUIRE(tether);
  tether->attached = true;
  tether->anchor_m = {0.5, 0.0};
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == settled + 1);
  tether->anchor_m = {0.5, 0.25};
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == settled + 2);
  tether->attached = false;
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == settled + 2);  // as it was before

  // The eye-bot's bottom light.
  sim::Entity& eb = *s->GetSpace().Find("eb0");
  REQUIRE(eb.leds);
  eb.leds->leds.front().color = Color::Green();
  CHECK(same_as_fresh(maker.Make(1)));
  CHECK(maker.Drawn() == settled + 3);
  maker.Make(1);
  CHECK(maker.Drawn() == settled + 3);
}

TEST_CASE("a frame that does not hold together is refused, not read past its end", "[webview]") {
  auto s = testing::Load(ThreeFootBots());
  webview::LookTable looks;
  webview::SnapshotMaker maker(*s, looks);
  webview::ClientView view;
  std::string out;
  webview::EncodeFrame(maker.Make(1), looks, view, false, out);
  for (std::size_t n = 0; n < out.size(); ++n) CHECK_THROWS_AS(webview::DecodeFrame(out.substr(0, n), 3), InputError);
  CHECK_THROWS_WITH(webview::DecodeFrame(out, 2), ContainsSubstring("a frame has 3 entities; the scene has 2"));
  CHECK_THROWS_WITH(webview::DecodeFrame(out + "x", 3), ContainsSubstring("1 bytes after its end"));
  std::string huge = out;
  const std::uint32_t looks_claimed = 0xffffffff;
  std::memcpy(huge.data() + 10, &looks_claimed, 4);
  CHECK_THROWS_WITH(webview::DecodeFrame(huge, 3), ContainsSubstring("claims 4294967295 looks"));
}

TEST_CASE("the scene names every entity", "[webview]") {
  testing::Experiment e;
  e.arena = R"(<foot-bot id="fb.0"><body position="0,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>)";
  auto s = testing::Load(e.Text());
  const std::string scene = webview::SceneJson(*s, "live", 1);
  CHECK_THAT(scene, ContainsSubstring("{\"id\":\"fb.0\",\"type\":\"foot-bot\",\"robot\":true,\"movable\":true}"));
  CHECK_THAT(scene, ContainsSubstring("\"arena\":{\"size\":[4,4,1],\"center\":[0,0,0.5]},\"floor\":null,"));
}

TEST_CASE("the scene carries the floor's colours, a cell a centimetre, row 0 at the lowest y", "[webview]") {
  testing::Experiment e;
  // Red where y < 0, blue above: the first half of the rows is red.
  e.arena += R"(<floor id="f" source="pattern" color="blue"><rectangle center="0,-1" size="4,2" color="red"/></floor>)";
  auto s = testing::Load(e.Text());
  const std::string scene = webview::SceneJson(*s, "live", 1);
  const auto at = scene.find("\"floor\":{\"columns\":400,\"rows\":400,\"rgb\":\"");
  REQUIRE(at != std::string::npos);
  const std::string rgb = scene.substr(scene.find("\"rgb\":\"", at) + 7, 400 * 400 * 4);
  CHECK(scene.substr(scene.find("\"rgb\":\"", at) + 7 + rgb.size(), 2) == "\"}");
  // Base 64 of 3 bytes is 4 characters: a red cell is "/wAA", a blue one "AAD/".
  CHECK(rgb.substr(0, 8) == "/wAA/wAA");
  CHECK(rgb.substr(199 * 400 * 4, 4) == "/wAA");
  CHECK(rgb.substr(200 * 400 * 4, 4) == "AAD/");
  CHECK(rgb.substr(rgb.size() - 4) == "AAD/");
}

}  // namespace
