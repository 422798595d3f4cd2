// footbot_light:default — 24 light sensors in a ring (laid out as the proximity ring: sensor i
// faces (i + 0.5) * 15 deg CCW from the front), 0.12 m above the base. The model is the light
// ring's (plugins/robots/generic/light_ring.h).
#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "plugins/robots/footbot/footbot_entity.h"
#include "plugins/robots/generic/light_ring.h"

namespace swarmanoid::plugins::footbot {
namespace {

class LightSensor final : public generic::LightRing<CCI_FootBotLightSensor> {
 public:
  LightSensor() : LightRing(kLightSensorHeight, "footbot_light") {}
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::LightSensor,
                           {.name = "footbot_light:default",
                            .short_description = "24 light sensors in a ring: the <light> entities, occluded by bodies",
                            .long_description = "Sensor i faces (i + 0.5) * 15 deg CCW from the front; each visible "
                                                "light adds intensity * max(0, cos) / (1 + (d / half_distance)^2), "
                                                "the sum clamped to [0, 1].",
                            .author = "swarmanoid",
                            .parameters = SWARMANOID_LIGHT_RING_PARAMETERS,
                            .robots = {"foot-bot"}})
