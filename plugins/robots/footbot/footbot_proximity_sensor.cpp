// footbot_proximity:default — 24 rays cast from the rim of the body outwards, each `range`
// metres long, against every body near the robot: the shared ring of rays
// (plugins/robots/generic/proximity_rays.h) at the foot-bot's sensor angles. Reading = 1 - d /
// range, 0 when nothing is hit; with noise_level > 0 a uniform value in [-noise_level,
// noise_level] is added, clamped to [0, 1].
#include <vector>

#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "plugins/robots/generic/proximity_rays.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::footbot {
namespace {

class ProximitySensor final : public CCI_FootBotProximitySensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    std::vector<math::Radians> angles;
    angles.reserve(readings_.size());
    for (const auto& r : readings_) angles.push_back(r.angle);
    // The rays are drawn at half the body's height.
    rays_.Attach(robot, simulation, xml, "footbot_proximity", angles, 0.1, 0.5 * robot.body.shape.Height());
  }
  void Update() override {
    rays_.Cast();
    for (std::size_t i = 0; i < kNumSensors; ++i) readings_[i].value = rays_.Value(i);
  }
  CCI_Sensor& Interface() override { return *this; }

 private:
  ProximityRays rays_;
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::ProximitySensor,
                           {.name = "footbot_proximity:default",
                            .short_description = "24 infrared proximity sensors in a ring",
                            .long_description = "Reading 1 - d/range in [0, 1]; sensor i faces "
                                                "(i + 0.5) * 15 degrees from the front.",
                            .author = "swarmanoid",
                            .parameters = {{"range", "double", "0.1", "m", "reach of each ray from the body's rim"},
                                           {"noise_level", "double", "0", "", "uniform noise amplitude added to each reading"}},
                            .robots = {"foot-bot"}})
