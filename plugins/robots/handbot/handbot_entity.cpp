// <hand-bot>: the climbing, grasping robot (geometry in handbot_entity.h).
#include "plugins/robots/handbot/handbot_entity.h"

#include "common/robots/handbot/ci_handbot_arms_actuator.h"
#include "common/robots/handbot/handbot_devices.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::handbot {

JointsPart::~JointsPart() = default;
RopePart::~RopePart() = default;

math::Radians ArmHeading(const sim::BodyPart& body, const JointsPart& joints, int side) {
  const math::Radians spread = side == 0 ? joints.aperture[0] : -joints.aperture[1];
  return (body.yaw + joints.head_rotation + spread).SignedNormalized();
}

math::Vector3 GripperPosition(const sim::BodyPart& body, const JointsPart& joints, int side) {
  // The arm's root sits beside the head's axis, on its own side; the arm points along its
  // heading, as long as its retracted length plus its extension.
  const math::Radians head = body.yaw + joints.head_rotation;
  const math::Vector2 root = body.position.head<2>() +
                             math::FromPolar(kArmSideOffset, head + math::Radians(side == 0 ? math::kPi / 2 : -math::kPi / 2));
  const math::Vector2 tip = root + math::FromPolar(kArmLength + joints.extension_m[side], ArmHeading(body, joints, side));
  return math::Vector3(tip.x(), tip.y(), body.position.z() + kHeadHeight);
}

namespace {

class HandBotType final : public sim::EntityType {
 public:
  void Build(const ConfigNode&, sim::Entity& e) override {
    e.body.shape.kind = sim::Shape::Kind::kCylinder;
    e.body.shape.radius = kBodyRadius;
    e.body.shape.height = kBodyHeight;
    // Movable: foot-bots carry it, its rope lifts it. It has no wheels of its own.
    e.body.movable = true;
    e.body.mass_kg = kMass;
    e.leds = std::make_unique<sim::LEDRingPart>();
    for (int i = 0; i < kNumLEDs; ++i) {
      const math::Radians a((i + 0.5) * math::kTwoPi / kNumLEDs);
      e.leds->leds.push_back({{kLEDRingRadius * a.Cos(), kLEDRingRadius * a.Sin(), kLEDRingHeight}, Color::Black()});
    }
    auto ring = std::make_unique<sim::GrippingRingPart>();
    ring->radius_m = kRingRadius;
    ring->z_bottom_m = kRingBottom;
    ring->z_top_m = kRingTop;
    e.AddPart(std::move(ring));
    e.AddPart(std::make_unique<sim::TetherPart>());
    e.AddPart(std::make_unique<JointsPart>());
    e.AddPart(std::make_unique<RopePart>());
  }
  bool IsRobot() const override { return true; }
};

}  // namespace
}  // namespace swarmanoid::plugins::handbot

SWARMANOID_REGISTER_ENTITY(swarmanoid::plugins::handbot::HandBotType,
                           {.name = "hand-bot",
                            .short_description = "The hand-bot: two arms with grippers on a turning head, a rope "
                                                 "launcher, 12 LEDs, a gripping ring",
                            .long_description = "Cylinder of radius 0.13 m and height 0.30 m, 2.5 kg; no wheels: it "
                                                "moves when foot-bots carry it or when its rope (in the ode engine) "
                                                "lifts it. Gripping ring r 0.13 m at 0.07-0.13 m; LEDs at 0.12 m; "
                                                "arms pivot at 0.24 m, 0.16 m long plus up to 0.12 m of extension.",
                            .author = "swarmanoid",
                            .devices = swarmanoid::DeviceNames<swarmanoid::HandBotDevices>()})
