// The media, on simulations built in code: the LED medium (what cameras see) and the
// range-and-bearing medium (what receivers hear), each created by its registered name.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <memory>
#include <set>
#include <vector>

#include "simulator/media/led_medium.h"
#include "simulator/media/range_and_bearing_medium.h"
#include "simulator/simulation.h"

using namespace swarmanoid;
using namespace swarmanoid::sim;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::WithinAbs;

namespace {

struct World {
  Simulation sim;
  World() {
    sim.SetFramework({.ticks_per_second = 10, .seed = 3});
    sim.SetArena(math::Vector3(6, 6, 2), math::Vector3(0, 0, 1));
  }
  // A static body at (x, y) heading `yaw_rad`, with LEDs at `offsets` (body frame).
  Entity& WithLEDs(const std::string& id, double x, double y, double yaw_rad, std::vector<math::Vector3> offsets) {
    auto e = std::make_unique<Entity>(id, "lamp");
    e->body.shape.radius = 0.05;
    e->body.shape.height = 0.1;
    e->body.position = math::Vector3(x, y, 0);
    e->body.SetYaw(math::Radians(yaw_rad));
    e->leds = std::make_unique<LEDRingPart>();
    for (const auto& o : offsets) e->leds->leds.push_back({o, Color::Red()});
    return sim.AddEntity(std::move(e));
  }
  template <typename T>
  T& AddMedium(const std::string& kind, const std::string& id) {
    return static_cast<T&>(sim.AddMedium(sim.Registry().Create<Medium>("medium", kind), id));
  }
};

std::set<std::string> SeenFrom(const Simulation& sim, const LEDMedium& medium, double x, double y, double r) {
  std::set<std::string> ids;
  medium.ForEachNear(math::Vector2(x, y), r, [&](const LEDMedium::LED& led) {
    ids.insert(sim.GetSpace().Entities()[led.entity]->Id());
  });
  return ids;
}

}  // namespace

TEST_CASE("media: the core registers led and range_and_bearing as plugins", "[media]") {
  Simulation sim;
  CHECK(sim.Registry().Names("medium") == std::vector<std::string>{"led", "range_and_bearing"});
  const auto* led = sim.Registry().Find("medium", "led");
  REQUIRE(led != nullptr);
  CHECK(led->info.library == "<core>");
  REQUIRE(led->info.parameters.size() == 1);
  CHECK(led->info.parameters[0].name == "cell");
  CHECK(led->info.parameters[0].unit == "m");
  CHECK_THROWS_WITH(sim.Registry().Create<Medium>("medium", "leds"),
                    ContainsSubstring("no medium named 'leds' is registered; did you mean 'led'?"));
}

TEST_CASE("led medium: lit LEDs at their turned offsets, refreshed in the update phase", "[media]") {
  World w;
  // Two LEDs 0.1 m in front and 0.1 m to the left of a body turned 90 degrees: in the arena they
  // are 0.1 m north and 0.1 m west of it.
  Entity& lamp = w.WithLEDs("lamp", 1, 1, M_PI / 2, {{0.1, 0, 0.2}, {0, 0.1, 0.3}});
  w.WithLEDs("far", -2.5, -2.5, 0, {{0, 0, 0.1}});
  LEDMedium& medium = w.AddMedium<LEDMedium>("led", "leds");
  CHECK(medium.Kind() == std::string("led"));
  w.sim.Start();  // the medium as the robots start

  REQUIRE(medium.LEDs().size() == 3);
  CHECK_THAT(medium.LEDs()[0].position_m.x(), WithinAbs(1.0, 1e-12));
  CHECK_THAT(medium.LEDs()[0].position_m.y(), WithinAbs(1.1, 1e-12));
  CHECK_THAT(medium.LEDs()[0].position_m.z(), WithinAbs(0.2, 1e-12));
  CHECK_THAT(medium.LEDs()[1].position_m.x(), WithinAbs(0.9, 1e-12));
  CHECK_THAT(medium.LEDs()[1].position_m.y(), WithinAbs(1.0, 1e-12));
  CHECK_THAT(medium.MaxHeight(), WithinAbs(0.3, 1e-12));
  CHECK(SeenFrom(w.sim, medium, 1, 1, 0.5) == std::set<std::string>{"lamp"});
  CHECK(SeenFrom(w.sim, medium, 0, 0, 5) == std::set<std::string>{"far", "lamp"});
  // The reach is inclusive and exact, not by cells: 0.1 m from (1, 1.2) is the first LED only.
  int near = 0;
  medium.ForEachNear(math::Vector2(1, 1.2), 0.1, [&](const LEDMedium::LED&) { ++near; });
  CHECK(near == 1);

  // An LED turned off is not in the medium after the next tick; a colour change shows then too.
  lamp.leds->leds[0].color = Color::Black();
  lamp.leds->leds[1].color = Color::Blue();
  CHECK(medium.LEDs().size() == 3);  // not before the update phase
  w.sim.Step();
  REQUIRE(medium.LEDs().size() == 2);
  CHECK(medium.LEDs()[0].color == Color::Blue());

  // A camera's blob of it: the LED 0.1 m west of the lamp, seen from the lamp's centre heading
  // east, is straight behind: angle pi, 0.1 m away.
  RandomStream random(1, "test");
  const ColoredBlob blob = LEDMedium::Blob(medium.LEDs()[0], math::Vector3(1, 1, 0), 1.0, 0.0, 0.0, random);
  CHECK(blob.color == Color::Blue());
  CHECK_THAT(std::abs(blob.angle.Value()), WithinAbs(M_PI, 1e-12));
  CHECK_THAT(blob.distance_m, WithinAbs(0.1, 1e-12));
}

TEST_CASE("range-and-bearing medium: a message of tick t is heard after its update, once", "[media]") {
  World w;
  auto robot = [&](const std::string& id, double x) -> Entity& {
    auto e = std::make_unique<Entity>(id, "radio");
    e->body.shape.radius = 0.05;
    e->body.shape.height = 0.1;
    e->body.position = math::Vector3(x, 0, 0);
    return w.sim.AddEntity(std::move(e));
  };
  Entity& a = robot("a", 0);
  Entity& b = robot("b", 2);
  auto& medium = w.AddMedium<RangeAndBearingMedium>("range_and_bearing", "rab");
  const std::size_t sa = medium.AddEmitter(a, 3.0, 0.1);
  const std::size_t sb = medium.AddEmitter(b, 0.5, 0.2);
  CHECK(medium.MaxRange() == 3.0);
  w.sim.Start();
  CHECK(medium.Messages().empty());  // nobody sent yet

  RangeAndBearingPayload payload{};
  payload[0] = 42;
  medium.Send(sa, payload);
  CHECK(medium.Messages().empty());  // not before the update phase
  w.sim.Step();
  REQUIRE(medium.Messages().size() == 1);
  const auto& m = medium.Messages()[0];
  CHECK(m.entity == a.Index());
  CHECK(m.data[0] == 42);
  CHECK(m.range_m == 3.0);
  CHECK_THAT(m.position_m.z(), WithinAbs(0.1, 1e-12));  // the device above the body's base
  int heard = 0;
  medium.ForEachNear(math::Vector2(2, 0), 2.0, [&](const RangeAndBearingMedium::Message&) { ++heard; });
  CHECK(heard == 1);
  medium.ForEachNear(math::Vector2(2, 0), 1.9, [&](const RangeAndBearingMedium::Message&) { ++heard; });
  CHECK(heard == 1);  // 2 m away: outside 1.9

  // The next tick without sending: nothing left; each sender's own slot.
  payload[0] = 7;
  medium.Send(sb, payload);
  w.sim.Step();
  REQUIRE(medium.Messages().size() == 1);
  CHECK(medium.Messages()[0].entity == b.Index());
  w.sim.Step();
  CHECK(medium.Messages().empty());
}

TEST_CASE("media: a device finds its medium by id, or the only one of its kind", "[media]") {
  World w;
  w.AddMedium<LEDMedium>("led", "first");
  w.AddMedium<LEDMedium>("led", "second");
  CHECK_THROWS_WITH(w.AddMedium<LEDMedium>("led", "first"), ContainsSubstring("duplicate medium id 'first'"));
  auto doc = ConfigDocument::Parse("<camera medium=\"secnd\"/>", "device.xml");
  CHECK_THROWS_WITH(FindMediumFor(w.sim, doc.Root(), "led"),
                    ContainsSubstring("device.xml:1: <camera> attribute 'medium': no <led> medium with id 'secnd' "
                                      "in <media>; did you mean 'second'?"));
  auto any = ConfigDocument::Parse("<camera/>", "device.xml");
  CHECK_THROWS_WITH(FindMediumFor(w.sim, any.Root(), "led"), ContainsSubstring("there are 2 <led> media"));
  auto named = ConfigDocument::Parse("<camera medium=\"second\"/>", "device.xml");
  CHECK(FindMediumFor(w.sim, named.Root(), "led").Id() == "second");
  CHECK_THROWS_WITH(FindMediumFor(w.sim, any.Root(), "range_and_bearing"),
                    ContainsSubstring("needs a <range_and_bearing> medium"));
}
