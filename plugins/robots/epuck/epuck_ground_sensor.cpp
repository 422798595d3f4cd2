// epuck_ground:default — the e-puck's 3 ground sensors under its front
// (ci_epuck_ground_sensor.h): the floor's grey level at each sensor (floor_sampling.h), 0 black
// .. 1 white, plus uniform noise in [-noise_level, noise_level], clamped to [0, 1].
#include <array>

#include "common/robots/epuck/ci_epuck_ground_sensor.h"
#include "plugins/robots/generic/floor_sampling.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::epuck {
namespace {

class GroundSensor final : public CCI_EPuckGroundSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    floor_ = &RequireFloor(simulation);
    noise_level_ = xml.GetInRange<double>("noise_level", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/epuck_ground");
  }
  void Update() override {
    std::array<double, kNumSensors> grey;
    SampleGrey(*robot_, *floor_, readings_, noise_level_, random_, grey);
    for (std::size_t i = 0; i < kNumSensors; ++i) readings_[i].value = grey[i];
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::FloorPart* floor_ = nullptr;
  double noise_level_ = 0.0;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins::epuck

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::epuck::GroundSensor,
                           {.name = "epuck_ground:default",
                            .short_description = "3 ground sensors under the front: the floor's grey level",
                            .long_description = "At 0.03 m ahead of the axis, 0.01 m apart (left, centre, right); 0 "
                                                "black .. 1 white, from the <floor> entity.",
                            .author = "swarmanoid",
                            .parameters = {{"noise_level", "double", "0", "",
                                            "uniform noise amplitude added to each reading (clamped to [0, 1])"}},
                            .robots = {"e-puck"}})
