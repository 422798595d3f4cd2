// differential_steering:default (sensor) — the wheel encoders: each wheel's speed as applied to
// the wheels in the last act phase (a blocked robot's wheels still turn: they slip), and the
// distance each rolled during the tick (speed * tick length). Noise: noise_std_dev (cm/s) of
// Gaussian noise on each speed; the distances follow the noisy speeds.
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {
namespace {

class DifferentialSteeringSensor final : public CCI_DifferentialSteeringSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    wheels_ = robot.wheels.get();
    if (!wheels_) throw InputError("the " + robot.Type() + " has no wheels");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1e3);
    dt_ = simulation.TickLength();
    random_ = simulation.MakeStream(robot.Id() + "/differential_steering_sensor");
    reading_.axle_length_cm = 100.0 * wheels_->interwheel_distance_m;
  }
  void Update() override {
    double l = wheels_->left_cm_s, r = wheels_->right_cm_s;
    if (noise_std_dev_ > 0) {
      l += random_.Gaussian(0, noise_std_dev_);
      r += random_.Gaussian(0, noise_std_dev_);
    }
    reading_.velocity_left_cm_s = l;
    reading_.velocity_right_cm_s = r;
    reading_.distance_left_cm = l * dt_;
    reading_.distance_right_cm = r * dt_;
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::WheelsPart* wheels_ = nullptr;
  double noise_std_dev_ = 0.0, dt_ = 0.1;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::DifferentialSteeringSensor,
                           {.name = "differential_steering:default",
                            .short_description = "Wheel encoders: each wheel's speed (cm/s) and distance this tick (cm)",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "cm/s", "Gaussian noise on each wheel's speed"}}})
