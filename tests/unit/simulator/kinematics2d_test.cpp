// kinematics2d's rules, on simulations built in code (Simulation's build API, no XML): wheels to
// pose along the arc, no overlap after any tick whatever the order, compounds from gripping.
// Bodies are hand-made wheeled discs without controllers: the test writes their wheel speeds.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "simulator/simulation.h"

using namespace swarmanoid;
using namespace swarmanoid::sim;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kRadius = 0.085;  // m, a foot-bot's
constexpr double kAxis = 0.14;     // m, between the wheels

struct World {
  Simulation sim;
  PhysicsEngine* engine = nullptr;

  explicit World(double ticks_per_second = 10) {
    sim.Loader().LoadCorePlugins();
    sim.SetFramework({.ticks_per_second = ticks_per_second, .seed = 1});
    sim.SetArena(math::Vector3(4, 4, 1), math::Vector3(0, 0, 0.5));
  }
  // A wheeled disc at (x, y) heading `yaw_deg`.
  Entity& Disc(const std::string& id, double x, double y, double yaw_deg = 0) {
    auto e = std::make_unique<Entity>(id, "disc");
    e->body.shape.kind = Shape::Kind::kCylinder;
    e->body.shape.radius = kRadius;
    e->body.shape.height = 0.1;
    e->body.movable = true;
    e->body.position = math::Vector3(x, y, 0);
    e->body.SetYaw(math::Radians(yaw_deg * M_PI / 180));
    e->wheels = std::make_unique<WheelsPart>();
    e->wheels->interwheel_distance_m = kAxis;
    e->AddPart(std::make_unique<GripperLinkPart>());
    return sim.AddEntity(std::move(e));
  }
  void Start() {
    engine = &sim.AddEngine(sim.Registry().Create<PhysicsEngine>("physics_engine", "kinematics2d"), "k2d");
    for (const auto& e : sim.GetSpace().Entities())
      if (e->body.movable) sim.AssignEngine(*e, *engine);
    sim.Start();
  }
  Entity& operator[](const std::string& id) { return *sim.GetSpace().Find(id); }
};

void Drive(Entity& e, double left_cm_s, double right_cm_s) {
  e.wheels->left_cm_s = left_cm_s;
  e.wheels->right_cm_s = right_cm_s;
}

// The smallest gap between two bodies' discs (m), negative when they overlap.
double Gap(const Entity& a, const Entity& b) {
  return (a.body.position.head<2>() - b.body.position.head<2>()).norm() - 2 * kRadius;
}

}  // namespace

TEST_CASE("kinematics2d: wheels to pose, exactly along the arc", "[kinematics2d]") {
  World w;
  Entity& straight = w.Disc("straight", -1, -1, 90);
  Entity& arc = w.Disc("arc", 1, 0);
  Entity& spin = w.Disc("spin", -1, 1);
  w.Start();
  Drive(straight, 10, 10);  // 0.1 m/s north
  Drive(arc, 5, 15);        // v = 0.1 m/s, w = 0.1 / 0.14 rad/s
  Drive(spin, -7, 7);       // in place
  for (int t = 0; t < 10; ++t) w.sim.Step();
  CHECK_THAT(straight.body.position.x(), WithinAbs(-1, 1e-12));
  CHECK_THAT(straight.body.position.y(), WithinAbs(-0.9, 1e-12));
  // After 1 s on a circle of radius v / w = 0.14 m: heading w, at r (sin w, 1 - cos w).
  const double omega = 0.1 / kAxis, r = 0.1 / omega;
  CHECK_THAT(arc.body.yaw.Value(), WithinAbs(omega, 1e-12));
  CHECK_THAT(arc.body.position.x(), WithinAbs(1 + r * std::sin(omega), 1e-12));
  CHECK_THAT(arc.body.position.y(), WithinAbs(r * (1 - std::cos(omega)), 1e-12));
  CHECK_THAT(spin.body.position.x(), WithinAbs(-1, 0));
  CHECK_THAT(spin.body.yaw.Value(), WithinAbs(0.14 / kAxis, 1e-12));
  CHECK(w.sim.Tick() == 10);
}

TEST_CASE("kinematics2d: no overlap after any tick; blocked bodies still turn", "[kinematics2d]") {
  World w;
  Entity& a = w.Disc("a", -0.3, 0, 0);
  Entity& b = w.Disc("b", 0.3, 0, 180);
  w.Start();
  Drive(a, 20, 20);
  Drive(b, 20, 20);
  double closest = 1;
  for (int t = 0; t < 30; ++t) {
    w.sim.Step();
    closest = std::min(closest, Gap(a, b));
    REQUIRE(Gap(a, b) >= 0);
  }
  CHECK(closest < 0.05);  // they did meet
  // Head on and blocked: turning in place is still allowed.
  Drive(a, -5, 5);
  const double x = a.body.position.x();
  w.sim.Step();
  CHECK(a.body.position.x() == x);
  CHECK(a.body.yaw.Value() > 0);
}

TEST_CASE("kinematics2d: the arena's border stops a body", "[kinematics2d]") {
  World w;
  Entity& a = w.Disc("a", 1.8, 0, 0);
  w.Start();
  Drive(a, 30, 30);
  for (int t = 0; t < 20; ++t) w.sim.Step();
  CHECK(a.body.position.x() + kRadius <= 2.0);
  CHECK(a.body.position.x() > 1.8);
}

TEST_CASE("kinematics2d: the outcome does not depend on the bodies' order", "[kinematics2d]") {
  // A crowd converging on the centre, added in one order and in the reverse one.
  auto run = [](bool reversed) {
    World w;
    std::vector<std::string> ids;
    for (int i = 0; i < 12; ++i) ids.push_back("d" + std::to_string(i));
    std::vector<int> order(12);
    for (int i = 0; i < 12; ++i) order[i] = reversed ? 11 - i : i;
    for (int i : order) {
      const double angle = 2 * M_PI * i / 12;
      w.Disc(ids[i], 0.8 * std::cos(angle), 0.8 * std::sin(angle), 180 + angle * 180 / M_PI);
    }
    w.Start();
    for (const auto& id : ids) Drive(w[id], 15, 14);
    for (int t = 0; t < 60; ++t) w.sim.Step();
    std::vector<double> poses;
    for (const auto& id : ids) {
      poses.push_back(w[id].body.position.x());
      poses.push_back(w[id].body.position.y());
      poses.push_back(w[id].body.yaw.Value());
    }
    for (std::size_t i = 0; i < ids.size(); ++i)
      for (std::size_t j = i + 1; j < ids.size(); ++j) CHECK(Gap(w[ids[i]], w[ids[j]]) >= 0);
    return poses;
  };
  CHECK(run(false) == run(true));
}

TEST_CASE("kinematics2d: a gripped pair moves as one compound, at the mean of the motions", "[kinematics2d]") {
  World w;
  Entity& a = w.Disc("a", 0, 0, 0);
  Entity& b = w.Disc("b", 2 * kRadius + 0.01, 0, 0);  // just ahead of a
  w.Start();
  a.FindPart<GripperLinkPart>()->gripped = &b;
  Drive(a, 10, 10);  // a drives at 0.1 m/s, b does not drive
  for (int t = 0; t < 10; ++t) w.sim.Step();
  // Half a's speed for both, their distance kept.
  CHECK_THAT(a.body.position.x(), WithinAbs(0.05, 1e-12));
  CHECK_THAT(b.body.position.x(), WithinAbs(2 * kRadius + 0.01 + 0.05, 1e-12));
  // Released: a goes on alone at full speed, b stays.
  a.FindPart<GripperLinkPart>()->gripped = nullptr;
  const double bx = b.body.position.x();
  Drive(a, -10, -10);
  for (int t = 0; t < 10; ++t) w.sim.Step();
  CHECK_THAT(a.body.position.x(), WithinAbs(-0.05, 1e-12));
  CHECK(b.body.position.x() == bx);
}
