// footbot_motor_ground:default and footbot_base_ground:default — the floor under the robot.
//
// Each sensor reads the floor's colour at its point (the robot's centre plus its offset turned
// by the robot's yaw) as a grey level, 0 black .. 1 white, from the <floor> entity (the shared
// sampling: plugins/robots/generic/floor_sampling.h).
//
// Motor ground (8 sensors under the motor base, r = 0.063 m, sensor i at (i + 0.5) * 45 deg
// CCW from the front): the analog grey level, plus uniform noise in [-noise_level,
// noise_level], clamped to [0, 1].
// Base ground (4 contact sensors at the rim of the base, r = 0.075 m, at 45, 135, 225, 315 deg:
// front-left, back-left, back-right, front-right): 1 when the grey level (with its noise) is at
// least `threshold`, 0 otherwise.
#include <algorithm>
#include <array>

#include "common/robots/footbot/ci_footbot_base_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "plugins/robots/footbot/footbot_entity.h"
#include "plugins/robots/generic/floor_sampling.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::footbot {
namespace {

class MotorGroundSensor final : public CCI_FootBotMotorGroundSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    floor_ = &RequireFloor(simulation);
    noise_level_ = xml.GetInRange<double>("noise_level", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/footbot_motor_ground");
    for (std::size_t i = 0; i < kNumSensors; ++i)
      readings_[i].offset_m = math::FromPolar(kMotorGroundRadius, math::Radians((i + 0.5) * math::kTwoPi / kNumSensors));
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

class BaseGroundSensor final : public CCI_FootBotBaseGroundSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    floor_ = &RequireFloor(simulation);
    noise_level_ = xml.GetInRange<double>("noise_level", 0.0, 0.0, 1.0);
    threshold_ = xml.GetInRange<double>("threshold", 0.5, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/footbot_base_ground");
    for (std::size_t i = 0; i < kNumSensors; ++i)
      readings_[i].offset_m = math::FromPolar(kBaseGroundRadius, math::Radians((2.0 * i + 1.0) * math::kPi / 4.0));
  }
  void Update() override {
    std::array<double, kNumSensors> grey;
    SampleGrey(*robot_, *floor_, readings_, noise_level_, random_, grey);
    for (std::size_t i = 0; i < kNumSensors; ++i) readings_[i].value = grey[i] >= threshold_ ? 1.0 : 0.0;
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::FloorPart* floor_ = nullptr;
  double noise_level_ = 0.0, threshold_ = 0.5;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::MotorGroundSensor,
                           {.name = "footbot_motor_ground:default",
                            .short_description = "8 ground sensors under the motor base: the floor's grey level",
                            .long_description = "Sensor i at (i + 0.5) * 45 deg CCW from the front, 0.063 m from "
                                                "the axis; 0 black .. 1 white, from the <floor> entity.",
                            .author = "swarmanoid",
                            .parameters = {{"noise_level", "double", "0", "",
                                            "uniform noise amplitude added to each reading (clamped to [0, 1])"}},
                            .robots = {"foot-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::BaseGroundSensor,
                           {.name = "footbot_base_ground:default",
                            .short_description = "4 contact ground sensors on the base: black (0) or white (1)",
                            .long_description = "At 45, 135, 225, 315 deg (front-left, back-left, back-right, "
                                                "front-right), 0.075 m from the axis; 1 when the grey level is at "
                                                "least the threshold.",
                            .author = "swarmanoid",
                            .parameters = {{"threshold", "double", "0.5", "", "grey level from which a sensor reads white"},
                                           {"noise_level", "double", "0", "",
                                            "uniform noise amplitude added to the grey level before the threshold"}},
                            .robots = {"foot-bot"}})
