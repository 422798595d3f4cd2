// <light id="l0" color="yellow" intensity="1"><body position="x,y,z"/></light> — a light
// source, with no body: robots drive through it, nothing is occluded by it. Like any entity it
// needs a <body> for its position (or a <distribute> block).
//
// It is a one-LED entity (its LED at its position, of its colour), so cameras see it through
// the LED media like any LED: a chain of coloured LEDs on the ceiling for the foot-bots'
// ceiling camera is a row of lights placed at the ceiling's height (intensity 0 when they
// should not count for the light sensors). Light sensors (footbot_light) read its intensity.
// Loop functions may change its colour (leds->leds[0].color), intensity (LightPart) and
// position (body.position) between ticks.
#include "simulator/drawing.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::entities {
namespace {

class LightType final : public sim::EntityType {
 public:
  void Build(const ConfigNode& xml, sim::Entity& e) override {
    e.body.shape.kind = sim::Shape::Kind::kCylinder;
    e.body.movable = false;
    e.body.solid = false;
    e.leds = std::make_unique<sim::LEDRingPart>();
    e.leds->leds.push_back({math::Vector3(0, 0, 0), xml.Get<Color>("color", Color::Yellow())});
    auto light = std::make_unique<sim::LightPart>();
    light->intensity = xml.GetInRange<double>("intensity", 1.0, 0.0, 1e6);
    e.AddPart(std::move(light));
  }
};

// A light: a glowing sphere in its colour (its first LED's, yellow when it has none), and a
// halo around it.
class LightDrawing final : public sim::EntityDrawing {
 public:
  void Draw(sim::Canvas& c, const sim::Entity& e) const override {
    const sim::Canvas::Frame f = sim::Canvas::BodyFrame(e);
    Color color = {255, 226, 70};
    if (e.leds && !e.leds->leds.empty()) color = e.leds->leds.front().color;
    const math::Vector3 center(0, 0, 0.5 * e.body.shape.Height());
    c.Sphere(f, center, 0.04, sim::ToRgba(color), sim::Shading::kGlow);
    c.Sphere(f, center, 0.08, sim::ToRgba(color, 70), sim::Shading::kHalo);
    c.Sphere(f, center, 0.14, sim::ToRgba(color, 34), sim::Shading::kHalo);
  }
  LookInputs LookInputsOf(const sim::Entity&) const override {
    return [](std::string&) {};  // the body and the LED only
  }
};

}  // namespace
}  // namespace swarmanoid::plugins::entities

SWARMANOID_REGISTER_ENTITY(swarmanoid::plugins::entities::LightType,
                           {.name = "light",
                            .short_description = "A light source and coloured LED, without a body",
                            .long_description = "Seen by light sensors (intensity) and by cameras through the LED "
                                                "media (colour); black or intensity 0 turns either off. Place it "
                                                "with <body position=\"x,y,z\"/>.",
                            .author = "swarmanoid",
                            .parameters = {{"color", "color", "yellow", "", "colour of its LED (black: invisible to cameras)"},
                                           {"intensity", "double", "1", "",
                                            "brightness for light sensors (0: invisible to them)"}}})
SWARMANOID_REGISTER_DRAWING(swarmanoid::plugins::entities::LightDrawing,
                            {.name = "light", .short_description = "A glowing sphere with a halo", .author = "swarmanoid"})
