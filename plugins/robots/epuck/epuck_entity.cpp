// <e-puck>: the small educational robot (geometry and sources in epuck_entity.h): two wheels, a
// ring of 8 LEDs and a body LED, an omnidirectional camera on top. Its devices are the rows of
// its device table (common/robots/epuck/epuck_devices.h): its own proximity ring and ground
// sensors (in this folder) and the devices several robots share (plugins/robots/generic/).
#include "plugins/robots/epuck/epuck_entity.h"

#include "common/math/angles.h"
#include "common/robots/epuck/epuck_devices.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::epuck {
namespace {

class EPuckType final : public sim::EntityType {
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
    // Ring LED i at -i * 45 degrees (clockwise from the front) on the rim, then the body LED.
    e.leds = std::make_unique<sim::LEDRingPart>();
    for (int i = 0; i < kNumRingLEDs; ++i) {
      const math::Radians a(-i * math::kTwoPi / kNumRingLEDs);
      e.leds->leds.push_back({{kLEDRingRadius * a.Cos(), kLEDRingRadius * a.Sin(), kLEDRingHeight}, Color::Black()});
    }
    e.leds->leds.push_back({{kBodyLEDX, 0.0, kBodyLEDHeight}, Color::Black()});
    auto camera = std::make_unique<sim::CameraMountPart>();
    camera->offset_m = math::Vector3(0, 0, kCameraHeight);
    e.AddPart(std::move(camera));
  }
  bool IsRobot() const override { return true; }
};

}  // namespace
}  // namespace swarmanoid::plugins::epuck

SWARMANOID_REGISTER_ENTITY(swarmanoid::plugins::epuck::EPuckType,
                           {.name = "e-puck",
                            .short_description = "The e-puck: two wheels, 8 IR proximity sensors, 3 ground sensors, "
                                                 "8 ring LEDs and a body LED, an omnidirectional camera",
                            .long_description = "Radius 0.035 m, height 0.045 m, 0.15 kg, inter-wheel distance "
                                                "0.053 m, wheel radius 0.0205 m, maximum wheel speed 12.8 cm/s; IR "
                                                "sensors at -15, -45, -90, -150, 150, 90, 45, 15 degrees reaching "
                                                "0.04 m; camera at 0.07 m (e-puck.org's figures).",
                            .author = "swarmanoid",
                            .devices = swarmanoid::DeviceNames<swarmanoid::EPuckDevices>()})
