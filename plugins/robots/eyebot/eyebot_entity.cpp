// <eye-bot>: the flying robot (geometry in eyebot_entity.h). It flies in the pointmass3d engine.
#include "plugins/robots/eyebot/eyebot_entity.h"

#include "common/robots/eyebot/eyebot_devices.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::eyebot {

CameraPart::~CameraPart() = default;
ScannerPart::~ScannerPart() = default;

namespace {

class EyeBotType final : public sim::EntityType {
 public:
  void Build(const ConfigNode&, sim::Entity& e) override {
    e.body.shape.kind = sim::Shape::Kind::kCylinder;
    e.body.shape.radius = kBodyRadius;
    e.body.shape.height = kBodyHeight;
    e.body.movable = true;
    e.body.mass_kg = kMass;
    // The bottom RGB light, as the one LED of the ring.
    e.leds = std::make_unique<sim::LEDRingPart>();
    e.leds->leds.push_back({{0.0, 0.0, kLightOffset}, Color::Black()});
    e.AddPart(std::make_unique<sim::FlightPart>());
    e.AddPart(std::make_unique<CameraPart>());
    e.AddPart(std::make_unique<ScannerPart>());
  }
  bool IsRobot() const override { return true; }
};

}  // namespace
}  // namespace swarmanoid::plugins::eyebot

SWARMANOID_REGISTER_ENTITY(swarmanoid::plugins::eyebot::EyeBotType,
                           {.name = "eye-bot",
                            .short_description = "The eye-bot: a quadrotor with a pan-tilt camera, a bottom RGB light, "
                                                 "a rotating distance scanner and a ceiling magnet",
                            .long_description = "Cylinder of radius 0.25 m and height 0.20 m, 0.8 kg; flies in the "
                                                "pointmass3d engine; its RGB light (LED 0) is 0.01 m below its base.",
                            .author = "swarmanoid",
                            .devices = swarmanoid::DeviceNames<swarmanoid::EyeBotDevices>()})
