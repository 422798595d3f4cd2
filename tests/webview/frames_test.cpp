// The viewer's frames: what a drawing draws becomes a look, shared by entities that look the
// same; frames carry only what changed; a frame read back is what was sent.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cstring>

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
  CHECK_THAT(scene, ContainsSubstring("\"arena\":{\"size\":[4,4,1],\"center\":[0,0,0.5]}"));
}

}  // namespace
