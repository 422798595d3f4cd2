// How a foot-bot looks (simplified from the real robot; nominal sizes, a resized body scales
// them), from its parts: the gripper's mount (turret) rotation, the gripper's jaws and link,
// the LED ring and the beacon.
//
//   side view                              top view (x = front)
//        __turret__        0.146 m               .---.
//   ____|__o_LEDs__|____   0.125 m  LEDs        / ,-. \     the turret's line and the
//  |    LED module     |   0.100 m  at r 0.085 | ( +==|=>   gripper point where the
//  |_______base________|   0.070 m              \ `-' /     turret is turned
//     [treel] [treel]      0.000 m                `---'
#include "plugins/robots/footbot/footbot_parts.h"
#include "simulator/drawing.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::footbot {
namespace {

using Frame = sim::Canvas::Frame;
using math::Vector3;

class FootBotDrawing final : public sim::EntityDrawing {
 public:
  void Draw(sim::Canvas& c, const sim::Entity& e) const override {
    const Frame f = sim::Canvas::BodyFrame(e);
    const double k = (e.body.shape.radius > 0 ? e.body.shape.radius : 0.085) / 0.085;
    const double kz = (e.body.shape.Height() > 0 ? e.body.shape.Height() : 0.146) / 0.146;
    if (c.CurrentDetail() == sim::Canvas::Detail::kTiny) {
      // A few pixels wide: one body, glowing in the LED ring's main colour (grey when off).
      const Color main = sim::Canvas::MainColor(e);
      if (main == Color::Black())
        c.Cylinder(f, {0, 0, 0}, 0.085 * k, 0.146 * kz, {196, 198, 204});
      else
        c.Cylinder(f, {0, 0, 0}, 0.085 * k, 0.146 * kz, sim::ToRgba(main), sim::Shading::kGlow);
      return;
    }
    // Treels under the base, then the base, the LED module and the turret.
    for (double side : {-1.0, 1.0})
      c.Box(f, {0, side * 0.054 * k, 0.022 * kz}, {0.11 * k, 0.026 * k, 0.044 * kz}, {28, 28, 30});
    c.Cylinder(f, {0, 0, 0.014 * kz}, 0.085 * k, 0.056 * kz, {70, 72, 80});
    c.Cylinder(f, {0, 0, 0.07 * kz}, 0.074 * k, 0.055 * kz, {196, 198, 204});
    const auto* mount = e.FindPart<sim::GripperMountPart>();
    const Frame t = f.Then({0, 0, 0}, mount ? mount->rotation.Value() : 0.0);
    c.Cylinder(t, {0, 0, 0.125 * kz}, 0.058 * k, 0.021 * kz, {238, 238, 240});
    // The turret's direction, drawn on its top so that it reads from above at any size.
    c.Box(t, {0.03 * k, 0, 0.146 * kz}, {0.056 * k, 0.012 * k, 0.004 * kz}, {40, 40, 46});
    // The gripper: an arm out of the LED module between LEDs 11 and 0, and two jaws at the
    // aperture the gripper actuator left them.
    const auto* jaws = e.FindPart<GripperStatePart>();
    const auto* link = e.FindPart<sim::GripperLinkPart>();
    const double aperture = jaws ? jaws->aperture.Value() : 0.0;
    const bool gripping = link && link->gripped != nullptr;
    const sim::Rgba jaw_color = gripping ? sim::kGripLinkColor : sim::Rgba{58, 58, 66};
    c.Box(t, {0.094 * k, 0, 0.1 * kz}, {0.04 * k, 0.016 * k, 0.014 * kz}, {58, 58, 66});
    for (double side : {-1.0, 1.0}) {
      const Frame jaw = t.Then({0.114 * k, side * 0.006 * k, 0}, side * 0.5 * aperture);
      c.Box(jaw, {0.011 * k, 0, 0.1 * kz}, {0.022 * k, 0.005 * k, 0.012 * kz}, jaw_color);
    }
    if (gripping) c.GripLink(t.origin + t.rotation * Vector3(0.13 * k, 0, 0.1 * kz), *link);
    c.Leds(e, f, 0.011 * k);
    // The beacon on top, when lit.
    const auto* beacon = e.FindPart<sim::SingleLEDPart>();
    if (beacon && beacon->color != Color::Black()) c.Led(f, beacon->offset_m, 0.016 * k, beacon->color);
  }
  // Draw reads, besides the body and the LED ring: the turret's rotation, the jaws' aperture,
  // whether the gripper holds something and where that is, and the beacon's colour.
  LookInputs LookInputsOf(const sim::Entity& e) const override {
    const auto* mount = e.FindPart<sim::GripperMountPart>();
    const auto* jaws = e.FindPart<GripperStatePart>();
    const auto* link = e.FindPart<sim::GripperLinkPart>();
    const auto* beacon = e.FindPart<sim::SingleLEDPart>();
    return [mount, jaws, link, beacon, &e](std::string& d) {
      auto put = [&d](const auto& v) { d.append(reinterpret_cast<const char*>(&v), sizeof v); };
      // The common case in one append: turret, jaws and beacon.
      struct {
        double rotation, aperture;
        Color beacon;
      } state{mount ? mount->rotation.Value() : 0.0, jaws ? jaws->aperture.Value() : 0.0,
              beacon ? beacon->color : Color::Black()};
      d.append(reinterpret_cast<const char*>(&state), 2 * sizeof(double) + sizeof(Color));
      if (link && link->gripped) {
        // The line to what it holds, drawn in the body frame, runs from the turret to the held body.
        put(link->gripped->body.position.x());
        put(link->gripped->body.position.y());
        for (double v : {e.body.position.x(), e.body.position.y(), e.body.orientation.x(), e.body.orientation.y(),
                         e.body.orientation.z(), e.body.orientation.w()})
          put(v);
      }
    };
  }
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_DRAWING(swarmanoid::plugins::footbot::FootBotDrawing,
                            {.name = "foot-bot",
                             .short_description = "The foot-bot: base, LED ring, turret with its gripper, beacon",
                             .author = "swarmanoid"})
