// epuck_proximity:default — the e-puck's 8 IR proximity sensors (ci_epuck_proximity_sensor.h):
// the generic ring of rays (plugins/robots/generic/proximity_rays.h) at the e-puck's sensor
// angles, cast from the rim of the body, each `range` metres long (0.04 m, as the robot's).
#include <vector>

#include "common/robots/epuck/ci_epuck_proximity_sensor.h"
#include "plugins/robots/epuck/epuck_entity.h"
#include "plugins/robots/generic/proximity_rays.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::epuck {
namespace {

class ProximitySensor final : public CCI_EPuckProximitySensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    std::vector<math::Radians> angles;
    for (const auto& r : readings_) angles.push_back(r.angle);
    rays_.Attach(robot, simulation, xml, "epuck_proximity", angles, kProximityRange, kProximityHeight);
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
}  // namespace swarmanoid::plugins::epuck

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::epuck::ProximitySensor,
                           {.name = "epuck_proximity:default",
                            .short_description = "8 infrared proximity sensors around the body",
                            .long_description = "Reading 1 - d/range in [0, 1]; sensor i (clockwise from the "
                                                "front-right) at -15, -45, -90, -150, 150, 90, 45, 15 degrees.",
                            .author = "swarmanoid",
                            .parameters = {{"range", "double", "0.04", "m", "reach of each ray from the body's rim"},
                                           {"noise_level", "double", "0", "", "uniform noise amplitude added to each reading"}},
                            .robots = {"e-puck"}})
