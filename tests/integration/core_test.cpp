// The core end to end: kinematics, sensing, no overlaps, determinism, the command line.
#include <catch2/catch_approx.hpp>

#include <cmath>

#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "integration/harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using Catch::Approx;

namespace {

const sim::Entity& Robot(const sim::Simulation& s, const std::string& id) {
  const sim::Entity* e = s.GetSpace().Find(id);
  REQUIRE(e != nullptr);
  return *e;
}

std::string DiffusionSwarm(int quantity, double half_side, unsigned threads, std::uint64_t seed) {
  Experiment e;
  e.framework = "<framework><system threads=\"" + std::to_string(threads) +
                "\"/><experiment length=\"0\" ticks_per_second=\"10\" random_seed=\"" + std::to_string(seed) +
                "\"/></framework>";
  e.controllers = R"(<controllers><footbot_diffusion_controller id="fdc" library="libfootbot_diffusion">
<actuators><differential_steering/><leds/></actuators><sensors><footbot_proximity/></sensors>
<params alpha="7.5" delta="0.1" velocity="10"/></footbot_diffusion_controller></controllers>)";
  const std::string side = std::to_string(2 * half_side + 0.4);
  e.arena_attributes = "size=\"" + side + "," + side + ",1\" center=\"0,0,0.5\"";
  const std::string h = std::to_string(half_side), w = std::to_string(half_side + 0.05);
  e.arena = "<box id=\"wn\" size=\"" + side + ",0.1,0.5\"><body position=\"0," + w + ",0\"/></box>"
            "<box id=\"ws\" size=\"" + side + ",0.1,0.5\"><body position=\"0,-" + w + ",0\"/></box>"
            "<box id=\"we\" size=\"0.1," + side + ",0.5\"><body position=\"" + w + ",0,0\"/></box>"
            "<box id=\"ww\" size=\"0.1," + side + ",0.5\"><body position=\"-" + w + ",0,0\"/></box>"
            "<cylinder id=\"p\" radius=\"0.3\" height=\"0.5\"><body position=\"0,0,0\"/></cylinder>"
            "<distribute><position method=\"uniform\" min=\"-" + h + ",-" + h + ",0\" max=\"" + h + "," + h + ",0\"/>"
            "<orientation method=\"uniform\" min=\"0,0,0\" max=\"360,0,0\"/>"
            "<entity quantity=\"" + std::to_string(quantity) + "\" max_trials=\"1000\"><foot-bot id=\"fb\"><controller config=\"fdc\"/></foot-bot></entity></distribute>";
  return e.Text();
}

// Every pair of bodies, the slow way: the test must not trust the grid it checks.
void CheckNoOverlap(const sim::Simulation& s) {
  const auto& entities = s.GetSpace().Entities();
  for (const auto& a : entities) {
    if (!a->body.movable) continue;
    const auto& ra = s.GetSpace().Body(s.GetSpace().BodyOf(*a));
    for (const auto& b : entities) {
      if (a.get() == b.get()) continue;
      const auto& rb = s.GetSpace().Body(s.GetSpace().BodyOf(*b));
      if (!rb.is_box) {
        const double d = (ra.center - rb.center).norm();
        if (d < ra.radius + rb.radius - 1e-9) FAIL(a->Id() << " overlaps " << b->Id() << " at tick " << s.Tick() << ", d=" << d);
      } else if (sim::Space::DiscHits(rb, ra.center, ra.radius - 1e-9)) {
        FAIL(a->Id() << " overlaps " << b->Id() << " at tick " << s.Tick());
      }
    }
  }
}

}  // namespace

TEST_CASE("a foot-bot drives straight at its wheel speed") {
  NoWarnings no_warnings;
  Experiment e;  // fb0 at the origin facing +x, both wheels 5 cm/s, 10 ticks per second
  auto s = Load(e.Text());
  for (int i = 0; i < 10; ++i) s->Step();
  const auto& fb = Robot(*s, "fb0");
  CHECK(fb.body.position.x() == Approx(0.05).epsilon(1e-12));
  CHECK(fb.body.position.y() == Approx(0.0).margin(1e-12));
  CHECK(fb.body.yaw.Value() == Approx(0.0).margin(1e-12));
  no_warnings.Check();
}

TEST_CASE("a foot-bot turns in place at (r - l) / L") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<actuators><differential_steering/></actuators><params left="-7" right="7"/></test_wheels_controller></controllers>)";
  auto s = Load(e.Text());
  s->Step();
  const auto& fb = Robot(*s, "fb0");
  // w = (0.07 + 0.07) / 0.14 = 1 rad/s, one tick of 0.1 s
  CHECK(fb.body.yaw.Value() == Approx(0.1).epsilon(1e-12));
  CHECK(fb.body.position.head<2>().norm() == Approx(0.0).margin(1e-12));
}

TEST_CASE("a foot-bot on an arc ends where the kinematic model says") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<actuators><differential_steering/></actuators><params left="5" right="10"/></test_wheels_controller></controllers>)";
  auto s = Load(e.Text());
  for (int i = 0; i < 20; ++i) s->Step();
  const auto& fb = Robot(*s, "fb0");
  // v = 0.075 m/s, w = 0.05/0.14 rad/s; after 2 s: theta = 2w, position on the circle of radius v/w
  const double v = 0.075, w = 0.05 / 0.14, t = 2.0, r = v / w;
  CHECK(fb.body.yaw.Value() == Approx(w * t).epsilon(1e-9));
  CHECK(fb.body.position.x() == Approx(r * std::sin(w * t)).epsilon(1e-9));
  CHECK(fb.body.position.y() == Approx(r * (1 - std::cos(w * t))).epsilon(1e-9));
}

TEST_CASE("a foot-bot stops at a wall instead of entering it") {
  Experiment e;
  e.arena = R"(<box id="wall" size="0.1,2,0.5"><body position="0.5,0,0"/></box>
<foot-bot id="fb0"><body position="0,0,0"/><controller config="wc"/></foot-bot>)";
  auto s = Load(e.Text());
  for (int i = 0; i < 200; ++i) s->Step();
  const auto& fb = Robot(*s, "fb0");
  CHECK(fb.body.position.x() <= 0.45 - 0.085 + 1e-9);
  CHECK(fb.body.position.x() > 0.45 - 0.085 - 0.006);  // got within one tick's travel
}

TEST_CASE("the proximity ring sees a wall ahead with the model's value") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<actuators><differential_steering/></actuators><sensors><footbot_proximity range="0.1"/></sensors>
<params left="0" right="0"/></test_wheels_controller></controllers>)";
  // Wall face at x = 0.135: 0.05 m beyond the body's rim along +x.
  e.arena = R"(<box id="wall" size="0.1,2,0.5"><body position="0.185,0,0"/></box>
<foot-bot id="fb0"><body position="0,0,0"/><controller config="wc"/></foot-bot>)";
  auto s = Load(e.Text());
  s->Step();
  auto* sensor = dynamic_cast<CCI_FootBotProximitySensor*>(&Robot(*s, "fb0").controllable->sensors.at(0)->Interface());
  REQUIRE(sensor != nullptr);
  const auto& r = sensor->GetReadings();
  // Sensor 0 faces a = +7.5 degrees from the rim point 0.085 (cos a, sin a): the ray meets the
  // face x = 0.135 after t = 0.135 / cos a - 0.085.
  const double a = math::kPi / 24;
  CHECK(r[0].value == Approx(1 - (0.135 / std::cos(a) - 0.085) / 0.1).epsilon(1e-9));
  CHECK(r[23].value == Approx(r[0].value).epsilon(1e-12));
  // Sensors facing sideways and backwards see nothing.
  for (std::size_t i = 3; i <= 20; ++i) CHECK(r[i].value == 0.0);
}

TEST_CASE("the diffusion swarm never overlaps over 1000 ticks") {
  auto s = Load(DiffusionSwarm(60, 1.5, 2, 3));
  REQUIRE(s->GetSpace().Robots().size() == 60);
  CheckNoOverlap(*s);
  double travelled = 0;
  const math::Vector2 start = Robot(*s, "fb0").body.position.head<2>();
  for (int t = 0; t < 1000; ++t) {
    s->Step();
    CheckNoOverlap(*s);
  }
  travelled = (Robot(*s, "fb0").body.position.head<2>() - start).norm();
  CHECK(travelled > 0.05);  // it did move
}

TEST_CASE("results are bit-identical for 1, 2 and 4 threads") {
  auto trajectory = [](unsigned threads) {
    auto s = Load(DiffusionSwarm(120, 2.5, threads, 11));
    std::vector<double> poses;
    for (int t = 0; t < 300; ++t) {
      s->Step();
      if (t % 50 == 49)
        for (const auto* r : s->GetSpace().Robots()) {
          poses.push_back(r->body.position.x());
          poses.push_back(r->body.position.y());
          poses.push_back(r->body.yaw.Value());
        }
    }
    return poses;
  };
  const auto one = trajectory(1);
  CHECK(one == trajectory(2));
  CHECK(one == trajectory(4));
}

TEST_CASE("another seed gives another trajectory, the same seed the same") {
  auto final_pose = [](std::uint64_t seed) {
    auto s = Load(DiffusionSwarm(30, 1.5, 1, seed));
    for (int t = 0; t < 200; ++t) s->Step();
    return Robot(*s, "fb5").body.position;
  };
  CHECK(final_pose(1) == final_pose(1));
  CHECK(final_pose(1) != final_pose(2));
}

TEST_CASE("the command line runs the demo and writes byte-identical output for any thread count") {
  const auto dir = std::filesystem::temp_directory_path() / ("swarmanoid_cli_determinism_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string output;
  const std::string base = "run experiments/diffusion.xml --out " + dir.string() + " --ticks 200 --set visualization/text/@period=1 ";
  REQUIRE(RunCli(base + "--threads 1 --set visualization/text/@file=" + (dir / "t1.csv").string(), &output) == 0);
  CHECK_THAT(output, ContainsSubstring("robots          21"));
  CHECK_THAT(output, ContainsSubstring("ticks           200"));
  CHECK_THAT(output, ContainsSubstring("robot-steps/s"));
  CHECK_THAT(output, ContainsSubstring("t1.csv"));
  REQUIRE(RunCli(base + "--threads 2 --set visualization/text/@file=" + (dir / "t2.csv").string()) == 0);
  const std::string a = ReadFile((dir / "t1.csv").string()), b = ReadFile((dir / "t2.csv").string());
  CHECK(a.rfind("tick,id,type,x,y,z,yaw", 0) == 0);
  CHECK(a.size() > 1000);
  CHECK(a == b);
  // 27 entities x 201 recorded ticks + header
  CHECK(std::count(a.begin(), a.end(), '\n') == 27 * 201 + 1);
}

TEST_CASE("the options set and seed override the file") {
  const auto dir = std::filesystem::temp_directory_path() / ("swarmanoid_cli_set_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "p.csv").string();
  std::string output;
  const std::string run = "run experiments/diffusion.xml --out " + dir.string();
  REQUIRE(RunCli(run + " --ticks 5 --set arena/distribute/entity/@quantity=5 --set visualization/text/@file=" + out, &output) == 0);
  CHECK_THAT(output, ContainsSubstring("robots          6"));
  REQUIRE(RunCli(run + " --ticks 5 --seed 1 --set visualization/text/@file=" + out) == 0);
  const std::string seed1 = ReadFile(out);
  REQUIRE(RunCli(run + " --ticks 5 --seed 2 --set visualization/text/@file=" + out) == 0);
  CHECK(seed1 != ReadFile(out));
}

TEST_CASE("query lists every plugin, and one in detail") {
  std::string output;
  REQUIRE(RunCli("query", &output) == 0);
  for (const char* name : {"footbot_diffusion_controller", "footbot_proximity:default", "differential_steering:default",
                           "leds:default", "kinematics2d", "box", "cylinder", "foot-bot", "text"})
    CHECK_THAT(output, ContainsSubstring(name));
  REQUIRE(RunCli("query footbot_proximity", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("noise_level"));
  CHECK_THAT(output, ContainsSubstring("robots: foot-bot"));
  CHECK(RunCli("query footbot_proximty", &output) == 1);
  CHECK_THAT(output, ContainsSubstring("did you mean"));
}

TEST_CASE("the help and the version tell the truth") {
  std::string output;
  REQUIRE(RunCli("--help", &output) == 0);
  for (const char* flag : {"run FILE", "--seed", "--threads", "--ticks", "--set", "--profile", "query", "--version"})
    CHECK_THAT(output, ContainsSubstring(flag));
  REQUIRE(RunCli("--version", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("swarmanoid 0.1.0"));
  const std::string out = (std::filesystem::temp_directory_path() / ("swarmanoid_cli_help_" + std::to_string(getpid()))).string();
  REQUIRE(RunCli("run experiments/diffusion.xml --out " + out + " --ticks 3 --profile --quiet", &output) == 0);
  CHECK(output.empty());
  REQUIRE(RunCli("run experiments/diffusion.xml --out " + out + " --ticks 3 --profile", &output) == 0);
  std::filesystem::remove_all(out);
  CHECK_THAT(output, ContainsSubstring("physics"));
}
