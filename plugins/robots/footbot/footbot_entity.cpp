// <foot-bot>: a wheeled robot of radius 0.085 m, with 12 LEDs in a ring and a controller; its
// LED ring is a gripping ring, its turret carries a gripper, a beacon lights its top.
#include "plugins/robots/footbot/footbot_entity.h"

#include "plugins/robots/footbot/footbot_parts.h"

#include "common/math/angles.h"
#include "common/robots/footbot/footbot_devices.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::footbot {
namespace {

class FootBotType final : public sim::EntityType {
 public:
  void Build(const ConfigNode&, sim::Entity& e) override {
    e.body.shape.kind = sim::Shape::Kind::kCylinder;
    e.body.shape.radius = kBodyRadius;
    e.body.shape.height = kBodyHeight;
    e.body.movable = true;
    e.body.mass_kg = kMass;
    e.wheels = std::make_unique<sim::WheelsPart>();
    e.wheels->interwheel_distance_m = kInterwheelDistance;
    e.wheels->wheel_radius_m = kWheelRadius;
    e.wheels->max_speed_cm_s = kMaxSpeed;
    // LED i at (i + 0.5) * 30 degrees counter-clockwise from the front.
    e.leds = std::make_unique<sim::LEDRingPart>();
    for (int i = 0; i < kNumLEDs; ++i) {
      const math::Radians a((i + 0.5) * math::kTwoPi / kNumLEDs);
      e.leds->leds.push_back({{kLEDRingRadius * a.Cos(), kLEDRingRadius * a.Sin(), kLEDRingHeight}, Color::Black()});
    }
    // Other foot-bots (and hand-bots) grip the LED ring.
    auto ring = std::make_unique<sim::GrippingRingPart>();
    ring->radius_m = kRingRadius;
    ring->z_bottom_m = kRingBottom;
    ring->z_top_m = kRingTop;
    e.AddPart(std::move(ring));
    e.AddPart(std::make_unique<sim::GripperLinkPart>());
    auto turret = std::make_unique<sim::GripperMountPart>();
    turret->max_speed_rad_s = kTurretMaxSpeed;
    e.AddPart(std::move(turret));
    auto beacon = std::make_unique<sim::SingleLEDPart>();
    beacon->offset_m = math::Vector3(0, 0, kBeaconHeight);
    e.AddPart(std::move(beacon));
    auto cameras = std::make_unique<sim::CameraMountPart>();
    cameras->offset_m = math::Vector3(0, 0, kCameraHeight);
    e.AddPart(std::move(cameras));
    e.AddPart(std::make_unique<GripperStatePart>());
    e.AddPart(std::make_unique<DistanceScannerPart>());
  }
  bool IsRobot() const override { return true; }
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_ENTITY(swarmanoid::plugins::footbot::FootBotType,
                           {.name = "foot-bot",
                            .short_description = "The foot-bot: wheeled, LED ring, gripper on a turret, beacon",
                            .long_description = "Radius 0.085 m, height 0.146 m, inter-wheel distance 0.14 m, "
                                                "12 LEDs at 0.1 m (also the gripping ring, r 0.085 m, "
                                                "0.08-0.12 m), maximum wheel speed 30 cm/s, gripper at "
                                                "0.1 m on a turret, beacon at 0.3 m, cameras at 0.288 m.",
                            .author = "swarmanoid",
                            .devices = swarmanoid::DeviceNames<swarmanoid::FootBotDevices>()})
