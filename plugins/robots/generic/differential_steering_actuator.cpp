// differential_steering:default — writes the commanded wheel speeds into the robot's wheels,
// clamped to the wheels' maximum, with optional Gaussian noise (cm/s) from the device's stream.
#include <algorithm>

#include "common/control_interface/ci_differential_steering_actuator.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {
namespace {

class DifferentialSteeringActuator final : public CCI_DifferentialSteeringActuator,
                                           public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    wheels_ = robot.wheels.get();
    if (!wheels_) throw InputError("the " + robot.Type() + " has no wheels");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1e3);
    random_ = simulation.MakeStream(robot.Id() + "/differential_steering");
  }
  void Update() override {
    double l = left_cm_s_, r = right_cm_s_;
    if (noise_std_dev_ > 0) {
      l += random_.Gaussian(0, noise_std_dev_);
      r += random_.Gaussian(0, noise_std_dev_);
    }
    const double max = wheels_->max_speed_cm_s;
    wheels_->left_cm_s = std::clamp(l, -max, max);
    wheels_->right_cm_s = std::clamp(r, -max, max);
  }
  void Reset() override { CCI_DifferentialSteeringActuator::Reset(); }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::WheelsPart* wheels_ = nullptr;
  double noise_std_dev_ = 0;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::DifferentialSteeringActuator,
                             {.name = "differential_steering:default",
                              .short_description = "Sets the speed of the two wheels (cm/s)",
                              .long_description = "Speeds beyond the wheels' maximum are clamped.",
                              .author = "swarmanoid",
                              .parameters = {{"noise_std_dev", "double", "0", "cm/s",
                                              "standard deviation of Gaussian noise added to each wheel"}}})
