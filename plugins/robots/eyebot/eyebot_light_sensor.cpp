// eyebot_light:default — 24 light sensors around the eye-bot's frame, half-way up its body
// (0.10 m above the base, the scanner's height), facing outwards horizontally: sensor i faces
// (i + 0.5) * 15 deg CCW from the front. The model is the foot-bot's light ring
// (plugins/robots/generic/light_ring.h): flying above the walls, an eye-bot sees lights the
// foot-bots below do not.
#include "common/robots/eyebot/ci_eyebot_light_sensor.h"
#include "plugins/robots/eyebot/eyebot_entity.h"
#include "plugins/robots/generic/light_ring.h"

namespace swarmanoid::plugins::eyebot {
namespace {

class LightSensor final : public generic::LightRing<CCI_EyeBotLightSensor> {
 public:
  LightSensor() : LightRing(kScannerHeight, "eyebot_light") {}
};

}  // namespace
}  // namespace swarmanoid::plugins::eyebot

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::eyebot::LightSensor,
                           {.name = "eyebot_light:default",
                            .short_description = "24 light sensors around the frame: the <light> entities, occluded by bodies",
                            .long_description = "Sensor i faces (i + 0.5) * 15 deg CCW from the front, 0.10 m above the "
                                                "base; each visible light adds intensity * max(0, cos) / (1 + (d / "
                                                "half_distance)^2), the sum clamped to [0, 1] (the foot-bot's model).",
                            .author = "swarmanoid",
                            .parameters = SWARMANOID_LIGHT_RING_PARAMETERS,
                            .robots = {"eye-bot"}})
