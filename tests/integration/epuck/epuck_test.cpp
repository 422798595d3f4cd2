// The e-puck, the fourth robot (common/robots/epuck/, plugins/robots/epuck/): listed by query,
// its devices in the simulator (its own IR ring and ground sensors, the shared wheels, LEDs,
// range and bearing and omnidirectional camera), its behavior controller on experiments/
// epuck_diffusion.xml, its Lua binding and its drawing.
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/robots/epuck/ci_epuck_ground_sensor.h"
#include "common/robots/epuck/ci_epuck_proximity_sensor.h"
#include "integration/devices/devices_harness.h"
#include "integration/lua/lua_test_helpers.h"
#include "simulator/drawing.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::lua;

namespace {

std::string EPuck(const std::string& id, const std::string& position, double yaw_deg, const std::string& config) {
  return "<e-puck id=\"" + id + "\"><body position=\"" + position + "\" orientation=\"" + std::to_string(yaw_deg) +
         ",0,0\"/><controller config=\"" + config + "\"/></e-puck>";
}

// A still e-puck with `sensors` and `actuators` (differential steering is added), in `arena`.
Experiment Still(const std::string& sensors, const std::string& actuators, const std::string& arena) {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, actuators, sensors) + "</controllers>";
  e.arena = arena;
  return e;
}

}  // namespace

TEST_CASE("e-puck: swarmanoid query lists it with every device it carries") {
  std::string out;
  REQUIRE(RunCli("query e-puck", &out) == 0);
  for (const char* item : {"e-puck ", "epuck_proximity:default", "epuck_ground:default", "differential_steering:default",
                           "leds:default", "range_and_bearing:default", "colored_blob_omnidirectional_camera:default",
                           "positioning:default", "battery:default"})
    CHECK_THAT(out, ContainsSubstring(item));
  CHECK_THAT(out, !ContainsSubstring("footbot_proximity"));
  REQUIRE(RunCli("query epuck", &out) == 0);
  CHECK_THAT(out, ContainsSubstring("epuck_ground:default"));
  // A foot-bot device is refused on an e-puck, naming who carries it.
  const std::string msg = LoadError(Still("<footbot_proximity/>", "", EPuck("ep0", "0,0,0", 0, "c")).Text());
  CHECK_THAT(msg, ContainsSubstring("the e-puck 'ep0' (line 5) has no sensor <footbot_proximity>; it is a device of: "
                                    "foot-bot"));
}

TEST_CASE("e-puck: a wall ahead is seen by the front IR sensors, at their published angles") {
  // The e-puck faces +x; the wall's face is at x = 0.045, 1 cm ahead of its rim (the sensors
  // reach 4 cm).
  auto s = Load(Still("<epuck_proximity/>", "",
                      EPuck("ep0", "0,0,0", 0, "c") + R"(<box id="wall" size="0.02,1,0.1"><body position="0.055,0,0"/></box>)")
                    .Text());
  s->Step();
  const auto& r = SensorOf<CCI_EPuckProximitySensor>(*s, "ep0").GetReadings();
  CHECK(r[0].angle.Value() == Approx(-15.0 * math::kPi / 180));
  CHECK(r[3].angle.Value() == Approx(-150.0 * math::kPi / 180));
  CHECK(r[7].angle.Value() == Approx(15.0 * math::kPi / 180));
  // A ray at angle a leaves the rim (0.035 m from the axis) and meets the wall after
  // 0.045 / cos(a) - 0.035 m: IR0 and IR7 (15 degrees) and IR1 and IR6 (45) see it.
  const auto expected = [](double degrees) { return 1.0 - (0.045 / std::cos(degrees * math::kPi / 180) - 0.035) / 0.04; };
  CHECK(r[0].value == Approx(expected(15)).margin(1e-9));
  CHECK(r[7].value == Approx(expected(15)).margin(1e-9));
  CHECK(r[1].value == Approx(expected(45)).margin(1e-9));
  CHECK(r[6].value == Approx(expected(45)).margin(1e-9));
  for (int i : {2, 3, 4, 5}) CHECK(r[i].value == 0.0);
  // The rays are the robot's perception part's, for the overlays.
  const auto* seen = RobotNamed(*s, "ep0").FindPart<sim::PerceptionPart>();
  REQUIRE(seen != nullptr);
  REQUIRE(seen->rays.size() == 8);
  CHECK(seen->rays[0].value == r[0].value);
  CHECK(seen->rays[0].range_m == 0.04);
}

TEST_CASE("e-puck: the ground sensors read the floor under its front, left to right") {
  // Black for y > 0.005 (under the left sensor only), white elsewhere.
  const std::string floor = R"(<floor id="f" source="pattern" color="white">
      <rectangle center="0.5,0.5075" size="1,1" color="black"/></floor>)";
  auto s = Load(Still("<epuck_ground/>", "", floor + EPuck("ep0", "0,0,0", 0, "c")).Text());
  s->Step();
  const auto& r = SensorOf<CCI_EPuckGroundSensor>(*s, "ep0").GetReadings();
  CHECK(r[0].offset_m.x() == Approx(0.03));
  CHECK(r[0].offset_m.y() == Approx(0.01));
  CHECK(r[2].offset_m.y() == Approx(-0.01));
  CHECK(r[0].value == 0.0);
  CHECK(r[1].value == 1.0);
  CHECK(r[2].value == 1.0);
}

TEST_CASE("e-puck: its omnidirectional camera sees another e-puck's LEDs; range and bearing reaches it") {
  Experiment e;
  e.controllers = "<controllers>" +
                  WheelsConfig("lit", 0, 0, "<leds/><range_and_bearing/>", "", "red") +
                  WheelsConfig("eye", 0, 0, "", R"(<colored_blob_omnidirectional_camera enabled="true"/><range_and_bearing/>)") +
                  "</controllers>";
  e.arena = EPuck("ep0", "0,0,0", 0, "eye") + EPuck("ep1", "0.3,0,0", 0, "lit");
  e.extra = R"(<media><led id="leds"/><range_and_bearing id="rab"/></media>)";
  auto s = Load(e.Text());
  s->Step();
  s->Step();
  const auto& blobs = SensorOf<CCI_ColoredBlobOmnidirectionalCameraSensor>(*s, "ep0").GetBlobs();
  // ep1's LEDs facing ep0 (its body hides the rest), all red, about 0.3 m ahead.
  REQUIRE(!blobs.empty());
  for (const auto& b : blobs) {
    CHECK(b.color == Color::Red());
    CHECK(std::abs(b.angle.Value()) < 0.2);
    CHECK(b.distance_m == Approx(0.3).margin(0.04));
  }
  const auto& packets = SensorOf<CCI_RangeAndBearingSensor>(*s, "ep0").GetPackets();
  REQUIRE(packets.size() == 1);
  CHECK(packets[0].range_m == Approx(0.3));
}

TEST_CASE("e-puck: epuck_diffusion.xml diffuses: the e-pucks move, stay in their pen and never overlap") {
  const std::string text = ReadFile(kSource + "/experiments/epuck_diffusion.xml");
  REQUIRE(!text.empty());
  auto s = Load(std::regex_replace(text, std::regex("<visualization>[\\s\\S]*</visualization>"), ""), {},
                kSource + "/experiments/epuck_diffusion.xml");
  const auto& robots = s->GetSpace().Robots();
  REQUIRE(robots.size() == 15);
  std::vector<math::Vector3> start;
  for (const auto* r : robots) start.push_back(r->body.position);
  bool avoided = false;
  for (int t = 0; t < 400; ++t) {
    s->Step();
    for (const auto& c : s->StateChanges()) avoided = avoided || c.change.to == "avoid";
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const auto& p = robots[i]->body.position;
      REQUIRE(std::abs(p.x()) < 0.7 - 0.035 + 1e-9);
      REQUIRE(std::abs(p.y()) < 0.7 - 0.035 + 1e-9);
      for (std::size_t j = i + 1; j < robots.size(); ++j)
        REQUIRE((p.head<2>() - robots[j]->body.position.head<2>()).norm() >= 0.07 - 1e-9);
    }
  }
  CHECK(avoided);
  int moved = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) moved += (robots[i]->body.position - start[i]).norm() > 0.1;
  CHECK(moved >= 10);
  // The LED ring shows the state: green or red, every robot.
  for (const auto* r : robots) {
    const Color c = r->leds->leds.front().color;
    const bool shows_state = c == Color::Green() || c == Color::Red();
    CHECK(shows_state);
  }
}

TEST_CASE("e-puck: a Lua controller drives it through its binding") {
  LogCapture log;
  Experiment e;
  e.controllers = LuaControllers(kScripts + "epuck.lua", "", "<epuck_proximity/><epuck_ground/><positioning/>",
                                 "<differential_steering/><leds/>");
  e.arena = R"(<floor id="f" source="color" color="white"/>)" + EPuck("ep0", "0,0,0", 0, "lc");
  auto s = Load(e.Text());
  for (int t = 0; t < 10; ++t) s->Step();
  CHECK_THAT(log.Text(), ContainsSubstring("[ep0] e-puck with 8 IR sensors, 3 ground sensors, 9 LEDs, ground 1.0"));
  const auto& ep = RobotNamed(*s, "ep0");
  CHECK(ep.body.position.x() > 0.05);  // 5 cm/s for 0.9 s
  CHECK(ep.leds->leds[8].color == Color::Blue());  // the body LED
  CHECK(ep.leds->leds[0].color == Color::Green());
}

TEST_CASE("e-puck: its drawing is registered by its home and draws its LEDs and camera") {
  auto s = Load(Still("", "<leds/>", EPuck("ep0", "0,0,0", 0, "c")).Text());
  REQUIRE(s->Registry().Find("drawing", "e-puck") != nullptr);
  auto drawing = s->Registry().Create<sim::EntityDrawing>("drawing", "e-puck");
  CHECK_FALSE(drawing->ReachesCeiling());
  struct Counter final : sim::Canvas {
    int spheres = 0, boxes = 0, cylinders = 0;
    Detail CurrentDetail() const override { return Detail::kFull; }
    double FloorZ() const override { return 0; }
    double CeilingZ() const override { return 1; }
    void Box(const Frame&, const math::Vector3&, const math::Vector3&, sim::Rgba, sim::Shading) override { ++boxes; }
    void Cylinder(const Frame&, const math::Vector3&, double, double, sim::Rgba, sim::Shading) override { ++cylinders; }
    void Disc(const Frame&, const math::Vector3&, double, sim::Rgba, sim::Shading) override {}
    void Sphere(const Frame&, const math::Vector3&, double, sim::Rgba, sim::Shading) override { ++spheres; }
    void WorldLine(const math::Vector3&, const math::Vector3&, sim::Rgba, float) override {}
  } canvas;
  drawing->Draw(canvas, RobotNamed(*s, "ep0"));
  CHECK(canvas.spheres == 9 + 1);  // 8 ring LEDs, the body LED, the camera
  CHECK(canvas.boxes == 3);        // two wheels, the lens
  CHECK(canvas.cylinders == 3);    // body, top board, camera mast
}
