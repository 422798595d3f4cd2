// How a hand-bot looks, from its body's size and its parts: the joints (head rotation, arm
// apertures, gripper jaws), the gripping ring, the LED ring and the rope (tether).
//
//   top view (x = front)          the arms open from the front axis (aperture 0 = folded
//        left arm  \   / right      forward, pi/2 = sideways); a gripper at each end; the
//                   [H]             rope goes up to the ceiling while the magnet holds
//                  [body]
#include <string>

#include "plugins/robots/handbot/handbot_entity.h"
#include "simulator/drawing.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::handbot {
namespace {

using Frame = sim::Canvas::Frame;
using math::Vector3;

class HandBotDrawing final : public sim::EntityDrawing {
 public:
  void Draw(sim::Canvas& c, const sim::Entity& e) const override {
    const Frame f = sim::Canvas::BodyFrame(e);
    const auto& shape = e.body.shape;
    const Vector3 size = shape.kind == sim::Shape::Kind::kBox
                             ? shape.size
                             : Vector3(2 * shape.radius, 2 * shape.radius, shape.height);
    const double sx = size.x() > 0 ? size.x() : 0.2, sy = size.y() > 0 ? size.y() : 0.2;
    const double sz = size.z() > 0 ? size.z() : 0.25;
    // Body (with its gripping ring) and head.
    if (shape.kind == sim::Shape::Kind::kCylinder)
      c.Cylinder(f, {0, 0, 0}, 0.5 * sx, 0.7 * sz, {120, 142, 172});
    else
      c.Box(f, {-0.1 * sx, 0, 0.35 * sz}, {0.8 * sx, sy, 0.7 * sz}, {120, 142, 172});
    if (const auto* ring = e.FindPart<sim::GrippingRingPart>())
      c.Cylinder(f, {0, 0, ring->z_bottom_m}, ring->radius_m + 0.004, ring->z_top_m - ring->z_bottom_m,
                 {70, 76, 92});
    // The joints as the actuators have moved them (folded, jaws open, when nothing moved them).
    const JointsPart no_joints;
    const auto* found = e.FindPart<JointsPart>();
    const JointsPart& joints = found ? *found : no_joints;
    const Frame h = f.Then({0.05 * sx, 0, 0}, joints.head_rotation.Value());
    c.Box(h, {0, 0, 0.82 * sz}, {0.35 * sx, 0.45 * sy, 0.3 * sz}, {84, 96, 128});
    // Arms from the head's front corners, each at its aperture, with a gripper at the end.
    const double arm_length = 0.55 * sx;
    for (int side : {1, -1}) {
      const int s = side > 0 ? 0 : 1;  // JointsPart: [0] left, [1] right
      const Frame arm = h.Then({0.15 * sx, side * 0.2 * sy, 0}, side * joints.aperture[s].Value());
      c.Box(arm, {0.5 * arm_length, 0, 0.8 * sz}, {arm_length, 0.08 * sy, 0.08 * sz}, {200, 204, 214});
      const double jaws = joints.gripper_aperture[s].Value();
      for (int jaw_side : {-1, 1}) {
        const Frame jaw = arm.Then({arm_length, 0, 0}, jaw_side * 0.5 * jaws);
        c.Box(jaw, {0.06 * sx, 0, 0.8 * sz}, {0.12 * sx, 0.03 * sy, 0.06 * sz}, {50, 50, 58});
      }
    }
    c.Leds(e, f, 0.012);
    // The rope: from the launcher on top up to its magnet on the ceiling while the tether holds.
    if (const auto* tether = e.FindPart<sim::TetherPart>(); tether && tether->attached) {
      const Vector3 top = f.origin + f.rotation * Vector3(0, 0, sz);
      c.WorldLine(top, {tether->anchor_m.x(), tether->anchor_m.y(), c.CeilingZ()}, {150, 110, 60, 255}, 2.0f);
    }
  }
  // Draw reads, besides the body and the LED ring: the gripping ring's size, the joints (head,
  // arm apertures, jaws), and the rope: whether it holds and, since its line runs to the ceiling
  // in the world, where the magnet is and where the body is while it holds.
  LookInputs LookInputsOf(const sim::Entity& e) const override {
    const auto* ring = e.FindPart<sim::GrippingRingPart>();
    const auto* joints = e.FindPart<JointsPart>();
    const auto* tether = e.FindPart<sim::TetherPart>();
    return [ring, joints, tether, &e](std::string& d) {
      auto put = [&d](double v) { d.append(reinterpret_cast<const char*>(&v), sizeof v); };
      if (ring)
        for (double v : {ring->radius_m, ring->z_bottom_m, ring->z_top_m}) put(v);
      if (joints)
        for (double v : {joints->head_rotation.Value(), joints->aperture[0].Value(), joints->aperture[1].Value(),
                         joints->gripper_aperture[0].Value(), joints->gripper_aperture[1].Value()})
          put(v);
      const bool holds = tether && tether->attached;
      d += static_cast<char>(holds);
      if (holds)
        for (double v : {tether->anchor_m.x(), tether->anchor_m.y(), e.body.position.x(), e.body.position.y(),
                         e.body.position.z(), e.body.orientation.x(), e.body.orientation.y(), e.body.orientation.z(),
                         e.body.orientation.w()})
          put(v);
    };
  }
  bool ReachesCeiling() const override { return true; }
};

}  // namespace
}  // namespace swarmanoid::plugins::handbot

SWARMANOID_REGISTER_DRAWING(swarmanoid::plugins::handbot::HandBotDrawing,
                            {.name = "hand-bot",
                             .short_description = "The hand-bot: body, ring, turning head with two arms and "
                                                  "grippers, LEDs, rope",
                             .author = "swarmanoid"})
