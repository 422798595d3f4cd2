// <foot-bot>: a wheeled robot of radius 0.085 m, with 12 LEDs in a ring and a controller.
#include "plugins/robots/footbot/footbot_entity.h"

#include "common/math/angles.h"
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
  }
  bool IsRobot() const override { return true; }
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_ENTITY(swarmanoid::plugins::footbot::FootBotType,
                           {.name = "foot-bot",
                            .short_description = "The foot-bot: wheeled, LED ring, proximity ring",
                            .long_description = "Radius 0.085 m, inter-wheel distance 0.14 m, 12 LEDs, "
                                                "maximum wheel speed 30 cm/s.",
                            .author = "swarmanoid"})
