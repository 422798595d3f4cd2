// How an eye-bot looks, from its body's size and its LED ring (LED 0 is the bottom RGB light):
//
//   top view                  a ring frame, a cross of arms with a rotor pair at each end,
//      (o)     (o)            the downward light under the body
//         \ __ /
//          |  |
//         / -- \            .
//      (o)     (o)
#include <algorithm>
#include <cmath>
#include <string>

#include "simulator/drawing.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::eyebot {
namespace {

using Frame = sim::Canvas::Frame;
using math::Vector3;

constexpr double kPi = 3.14159265358979323846;

class EyeBotDrawing final : public sim::EntityDrawing {
 public:
  void Draw(sim::Canvas& c, const sim::Entity& e) const override {
    const Frame f = sim::Canvas::BodyFrame(e);
    const auto& shape = e.body.shape;
    const double r =
        shape.kind == sim::Shape::Kind::kCylinder ? shape.radius : 0.5 * std::max(shape.size.x(), shape.size.y());
    const double radius = r > 0 ? r : 0.25;
    const double height = shape.Height() > 0 ? shape.Height() : 0.54;
    const double frame_z = 0.75 * height;
    // Legs and the core.
    for (int i = 0; i < 4; ++i) {
      const double a = kPi / 4 + i * kPi / 2;
      c.Box(f.Then({0.45 * radius * std::cos(a), 0.45 * radius * std::sin(a), 0}, a), {0, 0, 0.5 * frame_z},
            {0.03 * radius, 0.03 * radius, frame_z}, {60, 60, 66});
    }
    c.Cylinder(f, {0, 0, 0.35 * height}, 0.3 * radius, 0.5 * height, {64, 74, 90});
    // The ring of the frame, drawn as a thin flat cylinder edge, and the arms' cross.
    c.Cylinder(f, {0, 0, frame_z}, radius, 0.02 * height, {180, 184, 194});
    c.Cylinder(f, {0, 0, frame_z - 0.001}, 0.93 * radius, 0.022 * height + 0.002, {110, 114, 124});
    for (int i = 0; i < 2; ++i) {
      const Frame arm = f.Then({0, 0, 0}, kPi / 4 + i * kPi / 2);
      c.Box(arm, {0, 0, frame_z + 0.015 * height}, {2 * radius, 0.06 * radius, 0.03 * height}, {40, 40, 46});
    }
    // Rotors at the ends of the arms.
    for (int i = 0; i < 4; ++i) {
      const double a = kPi / 4 + i * kPi / 2;
      const Vector3 center(0.75 * radius * std::cos(a), 0.75 * radius * std::sin(a), frame_z + 0.04 * height);
      c.Disc(f, center, 0.28 * radius, {150, 156, 168});
      c.Cylinder(f, center - Vector3(0, 0, 0.02 * height), 0.05 * radius, 0.04 * height, {30, 30, 34});
    }
    // The downward light (LED 0 of the ring). Seen from above too, for clarity: the core's top
    // glows in its colour.
    Color light = Color::Black();
    if (e.leds) {
      c.Leds(e, f, 0.02 * radius / 0.25);
      if (!e.leds->leds.empty()) light = e.leds->leds.front().color;
    } else {
      c.Led(f, {0, 0, 0.33 * height}, 0.12 * radius, light);
    }
    if (light != Color::Black())
      c.Disc(f, {0, 0, 0.85 * height + 0.001}, 0.2 * radius, sim::ToRgba(light), sim::Shading::kGlow);
  }
  // Draw reads nothing besides the body and the LED ring.
  LookInputs LookInputsOf(const sim::Entity&) const override {
    return [](std::string&) {};
  }
  bool ReachesCeiling() const override { return true; }
};

}  // namespace
}  // namespace swarmanoid::plugins::eyebot

SWARMANOID_REGISTER_DRAWING(swarmanoid::plugins::eyebot::EyeBotDrawing,
                            {.name = "eye-bot",
                             .short_description = "The eye-bot: frame, rotors, legs, bottom light",
                             .author = "swarmanoid"})
