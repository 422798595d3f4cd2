// Several engines in one experiment: bodies of different engines never pass through each
// other, a compound across engines moves as one, results do not depend on the thread count,
// and experiments/heterogeneous.xml does what its README section says.
#include <catch2/catch_approx.hpp>

#include <filesystem>

#include "integration/heterogeneous/heterogeneous_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using Catch::Approx;

namespace {

constexpr double kTolerance = 0.003;  // m: ode's contacts are soft (see simulation.cpp)

std::vector<double> Poses(const sim::Simulation& s) {
  std::vector<double> poses;
  for (const auto& entity : s.GetSpace().Entities()) {
    const auto& b = entity->body;
    poses.insert(poses.end(), {b.position.x(), b.position.y(), b.position.z(), b.orientation.w(),
                               b.orientation.x(), b.orientation.y(), b.orientation.z()});
  }
  return poses;
}

// Foot-bots wandering (footbot_diffusion) in a walled square, half of them (x < 0 at the start)
// in kinematics2d and half in ode, with boxes in ode: a crowd where bodies of the two engines
// meet all the time.
std::string MixedCrowd(unsigned threads) {
  Experiment e;
  e.framework = "<framework><system threads=\"" + std::to_string(threads) +
                "\"/><experiment length=\"0\" ticks_per_second=\"10\" random_seed=\"5\"/></framework>";
  e.controllers = R"(<controllers><footbot_diffusion_controller id="fdc" library="libfootbot_diffusion">
<actuators><differential_steering/><leds/></actuators><sensors><footbot_proximity/></sensors>
<params alpha="7.5" delta="0.1" velocity="15"/></footbot_diffusion_controller></controllers>)";
  e.arena_attributes = R"(size="3,3,1" center="0,0,0.5")";
  e.arena = R"(<box id="wn" size="3,0.1,0.3"><body position="0,1.45,0"/></box>
<box id="ws" size="3,0.1,0.3"><body position="0,-1.45,0"/></box>
<box id="we" size="0.1,3,0.3"><body position="1.45,0,0"/></box>
<box id="ww" size="0.1,3,0.3"><body position="-1.45,0,0"/></box>
<box id="crate0" size="0.25,0.25,0.2" movable="true" mass="0.5"><body position="0.3,0.3,0"/></box>
<box id="crate1" size="0.25,0.25,0.2" movable="true" mass="0.5"><body position="-0.3,-0.3,0"/></box>
<distribute><position method="uniform" min="-1.2,-1.2,0" max="1.2,1.2,0"/>
<orientation method="uniform" min="0,0,0" max="360,0,0"/>
<entity quantity="16" max_trials="1000"><foot-bot id="fb"><controller config="fdc"/></foot-bot></entity></distribute>)";
  e.engines = R"(<physics_engines>
<kinematics2d id="k2d"><entities type="foot-bot" region_min="-1.5,-1.5" region_max="0,1.5"/></kinematics2d>
<ode id="ode"><entities type="foot-bot" region_min="0.000001,-1.5" region_max="1.5,1.5"/><entities type="box"/></ode>
</physics_engines>)";
  return e.Text();
}

}  // namespace

TEST_CASE("bodies of kinematics2d and ode never pass through each other") {
  NoWarnings no_warnings;
  auto s = Load(MixedCrowd(1));
  std::size_t in_ode = 0;
  for (const auto& e : s->GetSpace().Entities())
    if (e->engine && e->engine->Id() == "ode" && e->Type() == "foot-bot") ++in_ode;
  CHECK(in_ode > 3);
  CHECK(in_ode < 13);
  for (int i = 0; i < 300; ++i) {
    s->Step();
    const std::string overlap = FirstOverlap(*s, kTolerance);
    INFO("tick " << s->Tick() << ": " << overlap);
    REQUIRE(overlap.empty());
  }
  no_warnings.Check();
}

TEST_CASE("several engines give the same result for any thread count") {
  auto run = [](unsigned threads) {
    auto s = Load(MixedCrowd(threads));
    for (int i = 0; i < 100; ++i) s->Step();
    return Poses(*s);
  };
  const auto one = run(1);
  CHECK(one == run(2));
  CHECK(one == run(3));
}

TEST_CASE("a kinematics2d foot-bot meets an ode box and an ode foot-bot: neither passes through") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsController("go", 10, 10) + WheelsController("stay", 0, 0) + "</controllers>";
  e.arena = R"(<foot-bot id="k0"><body position="-1,0,0"/><controller config="go"/></foot-bot>
<box id="box" size="0.3,0.3,0.2" movable="true"><body position="-0.4,0,0"/></box>
<foot-bot id="o0"><body position="0.5,0.8,0"/><controller config="go"/></foot-bot>
<foot-bot id="k1"><body position="1.0,0.8,0"/><controller config="stay"/></foot-bot>)";
  e.engines = R"(<physics_engines><kinematics2d id="k2d"><entities id="k*"/></kinematics2d>
<ode id="ode"><entities id="o*"/><entities type="box"/></ode></physics_engines>)";
  auto s = Load(e.Text());
  for (int i = 0; i < 100; ++i) {
    s->Step();
    INFO("tick " << s->Tick());
    REQUIRE(FirstOverlap(*s, kTolerance).empty());
  }
  // Both drivers ended against what was in their way.
  CHECK(Find(*s, "k0").body.position.x() > -0.8);
  CHECK(Find(*s, "o0").body.position.x() == Approx(1.0 - 0.17).margin(0.02));
  CHECK(Find(*s, "k1").body.position.x() == Approx(1.0).margin(1e-12));  // the kinematic one is not pushed
}

TEST_CASE("foot-bots of kinematics2d gripping an ode hand-bot carry it: the compound moves as one") {
  NoWarnings no_warnings;
  Experiment e;
  e.controllers = R"(<controllers>)" + WheelsController("back", -5, -5) + R"(
<handbot_climb_controller id="hc" library="libheterogeneous_controllers">
<actuators><handbot_rope_launcher/></actuators><sensors><handbot_rope_launcher/></sensors>
<params start_tick="100000"/></handbot_climb_controller></controllers>)";
  // Two foot-bots touching the hand-bot from behind (at 140 and 220 degrees), facing +x.
  e.arena = R"(<hand-bot id="hb0"><body position="0,0,0"/><controller config="hc"/></hand-bot>
<foot-bot id="fb0"><body position="-0.1647,-0.1382,0"/><controller config="back"/></foot-bot>
<foot-bot id="fb1"><body position="-0.1647,0.1382,0"/><controller config="back"/></foot-bot>)";
  e.engines = R"(<physics_engines><kinematics2d id="k2d"><entities type="foot-bot"/></kinematics2d>
<ode id="ode"><entities type="hand-bot"/></ode></physics_engines>)";
  auto s = Load(e.Text());
  sim::Entity& hb = FindMutable(*s, "hb0");
  sim::Entity& fb0 = FindMutable(*s, "fb0");
  sim::Entity& fb1 = FindMutable(*s, "fb1");
  // Their grippers hold the ring (what footbot_gripper does when locked in reach).
  for (sim::Entity* fb : {&fb0, &fb1}) {
    auto* link = fb->FindPart<sim::GripperLinkPart>();
    REQUIRE(link != nullptr);
    link->gripped = &hb;
  }
  auto offset = [&](const sim::Entity& fb) { return fb.body.position.head<2>() - hb.body.position.head<2>(); };
  const math::Vector2 offset0 = offset(fb0), offset1 = offset(fb1);
  for (int i = 0; i < 50; ++i) s->Step();
  // 5 s backwards at 5 cm/s: 0.25 m along -x, all three together.
  CHECK(hb.body.position.x() == Approx(-0.25).margin(1e-9));
  CHECK(std::abs(hb.body.position.y()) < 1e-9);
  CHECK((offset(fb0) - offset0).norm() < 1e-9);
  CHECK((offset(fb1) - offset1).norm() < 1e-9);
  CHECK(FirstOverlap(*s, kTolerance).empty());
  // Let go: the hand-bot stays where it was left.
  for (sim::Entity* fb : {&fb0, &fb1}) fb->FindPart<sim::GripperLinkPart>()->gripped = nullptr;
  const math::Vector3 left_at = hb.body.position;
  for (int i = 0; i < 20; ++i) s->Step();
  CHECK((hb.body.position - left_at).norm() < 0.002);
  no_warnings.Check();
}

TEST_CASE("experiments/heterogeneous.xml: eye-bots mark the trail and foot-bots follow it and the hand-bot climbs") {
  NoWarnings no_warnings;
  auto doc = ConfigDocument::LoadFile(std::string(SWARMANOID_SOURCE_DIR) + "/experiments/heterogeneous.xml");
  const auto out = std::filesystem::temp_directory_path() / ("swarmanoid_heterogeneous_" + std::to_string(getpid()));
  std::filesystem::create_directories(out);
  doc.ApplyOverride("visualization/text/@file=" + (out / "poses.csv").string());
  doc.ApplyOverride("visualization/text/@states_file=" + (out / "states.csv").string());
  sim::RunOptions options;
  options.threads = 2;
  auto s = std::make_unique<sim::Simulation>();
  s->Load(doc, WithTestOutputs(options));
  // Three engines, each with its robot type.
  REQUIRE(s->Engines().size() == 3);
  for (const auto& e : s->GetSpace().Entities()) {
    if (!e->body.movable) continue;
    const std::string expected = e->Type() == "foot-bot" ? "k2d" : e->Type() == "hand-bot" ? "ode" : "flight";
    CHECK(e->engine->Id() == expected);
  }
  while (!s->IsFinished()) {
    s->Step();
    const std::string overlap = FirstOverlap(*s, kTolerance);
    INFO("tick " << s->Tick() << ": " << overlap);
    REQUIRE(overlap.empty());
  }
  s->Finish();
  const std::string states = ReadFile((out / "states.csv").string());
  std::filesystem::remove_all(out);
  // The state machines reported their way: every eye-bot marked, the hand-bot held.
  CHECK_THAT(states, ContainsSubstring("mark_waypoint,attach,mark,attached"));
  CHECK_THAT(states, ContainsSubstring("hb0,climb_rope,climb,hold,at_height"));
  // Every eye-bot hangs from the ceiling, lit.
  for (int k = 0; k < 4; ++k) {
    const sim::Entity& eb = Find(*s, "eb" + std::to_string(k));
    CHECK(eb.FindPart<sim::FlightPart>()->attached_to_ceiling);
    CHECK(eb.leds->leds[0].color != Color::Black());
  }
  // The foot-bots got to the end of the trail (white: done), under the blue light at (1.7, 0.7).
  int arrived = 0;
  for (int k = 0; k < 4; ++k) {
    const sim::Entity& fb = Find(*s, "fb" + std::to_string(k));
    if (fb.leds->leds[0].color == Color::White() && (fb.body.position.head<2>() - math::Vector2(1.7, 0.7)).norm() < 0.6)
      ++arrived;
  }
  CHECK(arrived >= 3);
  // The hand-bot climbed 0.6 m and holds there (green).
  const sim::Entity& hb = Find(*s, "hb0");
  CHECK(hb.body.position.z() == Approx(0.6).margin(0.01));
  CHECK(hb.leds->leds[0].color == Color::Green());
  no_warnings.Check();
}

TEST_CASE("experiments/heterogeneous.xml gives the same trajectories on 1 and 2 threads") {
  auto run = [](unsigned threads) {
    auto doc = ConfigDocument::LoadFile(std::string(SWARMANOID_SOURCE_DIR) + "/experiments/heterogeneous.xml");
    doc.ApplyOverride("visualization/text/@period=0");
    doc.ApplyOverride("visualization/text/@file=/dev/null");
    doc.ApplyOverride("visualization/text/@states_file=/dev/null");
    sim::RunOptions options;
    options.threads = threads;
    options.ticks = 300;
    options.output_anywhere = true;  // /dev/null
    auto s = std::make_unique<sim::Simulation>();
    s->Load(doc, options);
    s->Run();
    s->Finish();
    return Poses(*s);
  };
  CHECK(run(1) == run(2));
}
