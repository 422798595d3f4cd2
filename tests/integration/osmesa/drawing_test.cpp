// Entity drawings (simulator/drawing.h): registered by each type's home under the type's name,
// drawn from the entity's parts only; and the parts the overlays read (PerceptionPart).
#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "integration/harness.h"
#include "simulator/drawing.h"
#include "simulator/entity.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

// A canvas that records what is drawn, in world coordinates.
class RecordingCanvas final : public sim::Canvas {
 public:
  struct Solid {
    char kind;                  // 'b'ox, 'c'ylinder, 'd'isc, 's'phere
    math::Vector3 center;       // world
    Eigen::Matrix3d rotation;   // world
    sim::Rgba color;
  };
  struct Line {
    math::Vector3 a, b;
    sim::Rgba color;
  };
  std::vector<Solid> solids;
  std::vector<Line> lines;
  Detail detail = Detail::kFull;

  Detail CurrentDetail() const override { return detail; }
  double FloorZ() const override { return 0.0; }
  double CeilingZ() const override { return 2.0; }
  void Box(const Frame& f, const math::Vector3& c, const math::Vector3&, sim::Rgba color, sim::Shading) override {
    Add('b', f, c, color);
  }
  void Cylinder(const Frame& f, const math::Vector3& c, double, double, sim::Rgba color, sim::Shading) override {
    Add('c', f, c, color);
  }
  void Disc(const Frame& f, const math::Vector3& c, double, sim::Rgba color, sim::Shading) override {
    Add('d', f, c, color);
  }
  void Sphere(const Frame& f, const math::Vector3& c, double, sim::Rgba color, sim::Shading) override {
    Add('s', f, c, color);
  }
  void WorldLine(const math::Vector3& a, const math::Vector3& b, sim::Rgba color, float) override {
    lines.push_back({a, b, color});
  }

 private:
  void Add(char kind, const Frame& f, const math::Vector3& c, sim::Rgba color) {
    solids.push_back({kind, f.origin + f.rotation * c, f.rotation, color});
  }
};

std::unique_ptr<sim::EntityDrawing> DrawingOf(sim::Simulation& s, const std::string& type) {
  REQUIRE(s.Registry().Find("drawing", type) != nullptr);
  return s.Registry().Create<sim::EntityDrawing>("drawing", type);
}

double Yaw(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

}  // namespace

TEST_CASE("drawings: every entity type of the core and of the robots has one, found by its type") {
  Experiment e;
  auto s = Load(e.Text());
  for (const char* type : {"foot-bot", "hand-bot", "eye-bot", "box", "cylinder", "light"}) {
    INFO(type);
    CHECK(s->Registry().Find("drawing", type) != nullptr);
  }
  CHECK_FALSE(DrawingOf(*s, "foot-bot")->ReachesCeiling());
  CHECK(DrawingOf(*s, "hand-bot")->ReachesCeiling());
  CHECK(DrawingOf(*s, "eye-bot")->ReachesCeiling());
  CHECK(s->Registry().Find("drawing", "floor") == nullptr);  // not solid: nothing is drawn
}

TEST_CASE("drawings: a foot-bot is drawn from its parts (the turret's rotation), not its controller") {
  // The controller drives only the wheels: no turret device anywhere.
  Experiment e;
  auto s = Load(e.Text());
  sim::Entity& fb = *s->GetSpace().Find("fb0");
  auto drawing = DrawingOf(*s, "foot-bot");
  RecordingCanvas before, after;
  drawing->Draw(before, fb);
  // The turret's mount is a core part: turning it turns the turret, the gripper and its jaws.
  fb.FindPart<sim::GripperMountPart>()->rotation = math::Radians(math::kPi / 2);
  drawing->Draw(after, fb);
  REQUIRE(before.solids.size() == after.solids.size());
  int turned = 0;
  for (std::size_t i = 0; i < before.solids.size(); ++i)
    if (std::abs(Yaw(after.solids[i].rotation) - Yaw(before.solids[i].rotation) - math::kPi / 2) < 1e-9) ++turned;
  // Turret, its line, the gripper's arm and two jaws.
  CHECK(turned == 5);
  // LEDs are drawn in their colours (the LED ring part): 12, off.
  int leds = 0;
  for (const auto& solid : after.solids) leds += solid.kind == 's';
  CHECK(leds == 12);
}

TEST_CASE("drawings: a hand-bot's rope is drawn while its tether holds") {
  Experiment e;
  e.arena += R"(<hand-bot id="hb0"><body position="1,1,0"/><controller config="hc"/></hand-bot>)";
  e.controllers = R"(<controllers>
  <test_wheels_controller id="wc" library="libtest_controllers">
    <actuators><differential_steering implementation="default"/></actuators><params left="0" right="0"/>
  </test_wheels_controller>
  <test_throwing_controller id="hc" library="libtest_controllers"><params throw_at="1000"/></test_throwing_controller>
</controllers>)";
  e.engines = R"(<physics_engines><kinematics2d id="k2d"><entities type="foot-bot"/></kinematics2d>
    <ode id="ode"><entities type="hand-bot"/></ode></physics_engines>)";
  auto s = Load(e.Text());
  sim::Entity& hb = *s->GetSpace().Find("hb0");
  auto drawing = DrawingOf(*s, "hand-bot");
  RecordingCanvas loose, hanging;
  drawing->Draw(loose, hb);
  CHECK(loose.lines.empty());
  auto* tether = hb.FindPart<sim::TetherPart>();
  tether->attached = true;
  tether->anchor_m = math::Vector2(1.2, 0.9);
  drawing->Draw(hanging, hb);
  REQUIRE(hanging.lines.size() == 1);
  CHECK(hanging.lines[0].b.x() == Catch::Approx(1.2));
  CHECK(hanging.lines[0].b.y() == Catch::Approx(0.9));
  CHECK(hanging.lines[0].b.z() == Catch::Approx(2.0));  // the canvas's ceiling
}

TEST_CASE("perception part: the proximity rays the overlay draws are the sensor's readings") {
  Experiment e;
  e.arena += R"(<box id="wall" size="0.1,2,0.5"><body position="0.15,0,0"/></box>)";
  auto s = Load(e.Text());
  s->Step();
  const sim::Entity& fb = *s->GetSpace().Find("fb0");
  const auto* seen = fb.FindPart<sim::PerceptionPart>();
  REQUIRE(seen != nullptr);
  REQUIRE(seen->rays.size() == CCI_FootBotProximitySensor::kNumSensors);
  const auto& sensor = fb.controllable->Controller().GetSensor<CCI_FootBotProximitySensor>("footbot_proximity");
  bool any_hit = false;
  for (std::size_t i = 0; i < seen->rays.size(); ++i) {
    CHECK(seen->rays[i].value == sensor.GetReadings()[i].value);
    CHECK(seen->rays[i].angle.Value() == sensor.GetReadings()[i].angle.Value());
    CHECK(seen->rays[i].range_m == 0.1);
    CHECK(seen->rays[i].start_m == fb.body.shape.radius);
    any_hit = any_hit || seen->rays[i].value > 0;
  }
  CHECK(any_hit);
  CHECK_FALSE(seen->has_messages);  // no range-and-bearing sensor
}
