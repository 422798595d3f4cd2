// How an e-puck looks (simplified; nominal sizes, a resized body scales them), from its parts:
// its LED ring and body LED, and its camera mount.
//
//   side view                                top view (x = front)
//          (o)         camera                      .---.
//   _______|_______    0.045 m top board          / 7 0 1\    ring LEDs 0-7, the body LED
//  |  o o LEDs o o |   0.038 m                    |6 (8) 2|   in the middle, a dark lens
//  |____[wheel]____|   0.000 m                    \ 5 4 3/    at the front
//                                                  '---'
#include <algorithm>

#include "plugins/robots/epuck/epuck_entity.h"
#include "simulator/drawing.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::epuck {
namespace {

using Frame = sim::Canvas::Frame;

class EPuckDrawing final : public sim::EntityDrawing {
 public:
  void Draw(sim::Canvas& c, const sim::Entity& e) const override {
    const Frame f = sim::Canvas::BodyFrame(e);
    const double k = (e.body.shape.radius > 0 ? e.body.shape.radius : kBodyRadius) / kBodyRadius;
    const double kz = (e.body.shape.Height() > 0 ? e.body.shape.Height() : kBodyHeight) / kBodyHeight;
    if (c.CurrentDetail() == sim::Canvas::Detail::kTiny) {
      // A few pixels wide: one body, glowing in its LEDs' main colour (green-grey when off).
      const Color main = sim::Canvas::MainColor(e);
      if (main == Color::Black())
        c.Cylinder(f, {0, 0, 0}, kBodyRadius * k, kBodyHeight * kz, {150, 178, 150});
      else
        c.Cylinder(f, {0, 0, 0}, kBodyRadius * k, kBodyHeight * kz, sim::ToRgba(main), sim::Shading::kGlow);
      return;
    }
    // The wheels on both sides, the body and its top board, the camera's lens at the front.
    for (double side : {-1.0, 1.0})
      c.Box(f, {0, side * 0.5 * kInterwheelDistance * k, kWheelRadius * kz},
            {2 * kWheelRadius * k, 0.004 * k, 2 * kWheelRadius * kz}, {30, 30, 34});
    c.Cylinder(f, {0, 0, 0.003 * kz}, 0.97 * kBodyRadius * k, 0.031 * kz, {150, 178, 150});
    c.Cylinder(f, {0, 0, 0.034 * kz}, kBodyRadius * k, 0.011 * kz, {38, 92, 58});
    c.Box(f, {0.031 * k, 0, 0.022 * kz}, {0.006 * k, 0.008 * k, 0.008 * kz}, {20, 20, 24});
    // The omnidirectional camera on its mast, when it has one.
    if (const auto* camera = e.FindPart<sim::CameraMountPart>()) {
      const double top = 0.045 * kz;
      const double mast = std::max(0.0, camera->offset_m.z() - top);
      c.Cylinder(f, {0, 0, top}, 0.006 * k, mast, {210, 214, 222});
      c.Sphere(f, camera->offset_m, 0.009 * k, {120, 150, 190});
    }
    c.Leds(e, f, 0.0035 * k);
  }
  // Draw reads, besides the body and the LEDs, the camera mount's offset.
  LookInputs LookInputsOf(const sim::Entity& e) const override {
    const auto* camera = e.FindPart<sim::CameraMountPart>();
    return [camera](std::string& d) {
      if (camera) d.append(reinterpret_cast<const char*>(camera->offset_m.data()), 3 * sizeof(double));
    };
  }
};

}  // namespace
}  // namespace swarmanoid::plugins::epuck

SWARMANOID_REGISTER_DRAWING(swarmanoid::plugins::epuck::EPuckDrawing,
                            {.name = "e-puck",
                             .short_description = "The e-puck: wheels, body, LED ring and body LED, camera mast",
                             .author = "swarmanoid"})
