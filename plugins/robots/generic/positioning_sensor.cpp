// positioning:default — the ground truth pose of the robot (a simulated GPS or tracking
// system), for debugging and loop functions. Noise: noise_std_dev (m) of Gaussian noise on
// each coordinate, angle_noise_std_dev (rad) of Gaussian noise on the yaw.
#include <Eigen/Geometry>

#include "common/control_interface/ci_positioning_sensor.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {
namespace {

class PositioningSensor final : public CCI_PositioningSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1e3);
    angle_noise_std_dev_ = xml.GetInRange<double>("angle_noise_std_dev", 0.0, 0.0, 10.0);
    random_ = simulation.MakeStream(robot.Id() + "/positioning");
  }
  void Update() override {
    reading_.position_m = robot_->body.position;
    reading_.orientation = robot_->body.orientation;
    if (noise_std_dev_ > 0)
      for (int i = 0; i < 3; ++i) reading_.position_m[i] += random_.Gaussian(0, noise_std_dev_);
    if (angle_noise_std_dev_ > 0)
      reading_.orientation =
          math::Quaternion(Eigen::AngleAxisd(random_.Gaussian(0, angle_noise_std_dev_), math::Vector3::UnitZ())) *
          reading_.orientation;
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  double noise_std_dev_ = 0.0, angle_noise_std_dev_ = 0.0;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::PositioningSensor,
                           {.name = "positioning:default",
                            .short_description = "Ground truth position (m) and orientation in the arena frame",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "m", "Gaussian noise on each coordinate"},
                                           {"angle_noise_std_dev", "double", "0", "rad", "Gaussian noise on the yaw"}}})
