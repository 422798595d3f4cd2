// battery:default — the charge left, draining with time and motion. Each tick:
//
//   drain = idle_discharge * dt + motion_discharge * (metres moved) + rotation_discharge * (radians turned)
//
// over the last tick (from the body's pose), and the charge (in [0, 1] of full) drops by it,
// never below 0. time_left_s is the charge over the drain rate of the last tick (< 0 when
// nothing drains). The battery informs; an empty one does not stop the robot. Noise:
// noise_level, uniform noise in [-noise_level, noise_level] on the reported charge (clamped
// to [0, 1]; the battery itself is exact).
#include <algorithm>
#include <cmath>

#include "common/control_interface/ci_battery_sensor.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {
namespace {

class BatterySensor final : public CCI_BatterySensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    start_ = xml.GetInRange<double>("start_charge", 1.0, 0.0, 1.0);
    idle_ = xml.GetInRange<double>("idle_discharge", 1e-5, 0.0, 1e3);
    motion_ = xml.GetInRange<double>("motion_discharge", 1e-3, 0.0, 1e3);
    rotation_ = xml.GetInRange<double>("rotation_discharge", 1e-4, 0.0, 1e3);
    noise_level_ = xml.GetInRange<double>("noise_level", 0.0, 0.0, 1.0);
    dt_ = simulation.TickLength();
    random_ = simulation.MakeStream(robot.Id() + "/battery");
    Reset();
  }
  void Update() override {
    const sim::BodyPart& b = robot_->body;
    const double moved = (b.position - last_position_).norm();
    const double turned = std::abs(math::AngleDifference(b.yaw, last_yaw_).Value());
    last_position_ = b.position;
    last_yaw_ = b.yaw;
    const double drain = idle_ * dt_ + motion_ * moved + rotation_ * turned;
    charge_ = std::max(0.0, charge_ - drain);
    reading_.time_left_s = drain > 0 ? charge_ / (drain / dt_) : -1.0;
    double shown = charge_;
    if (noise_level_ > 0) shown = std::clamp(shown + random_.Uniform(-noise_level_, noise_level_), 0.0, 1.0);
    reading_.available_charge = shown;
  }
  void Reset() override {
    charge_ = start_;
    last_position_ = robot_->body.position;
    last_yaw_ = robot_->body.yaw;
    reading_ = {charge_, -1.0};
    random_.Reset();
  }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  double start_ = 1.0, idle_ = 0.0, motion_ = 0.0, rotation_ = 0.0, noise_level_ = 0.0, dt_ = 0.1;
  double charge_ = 1.0;
  math::Vector3 last_position_ = math::Vector3::Zero();
  math::Radians last_yaw_;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::BatterySensor,
                           {.name = "battery:default",
                            .short_description = "Charge left (0..1) and time left at the current drain",
                            .long_description = "Drains idle_discharge per second plus motion_discharge per metre and "
                                                "rotation_discharge per radian.",
                            .author = "swarmanoid",
                            .parameters = {{"start_charge", "double", "1", "", "charge at the start, fraction of full"},
                                           {"idle_discharge", "double", "1e-05", "1/s", "fraction of full lost per second"},
                                           {"motion_discharge", "double", "0.001", "1/m", "fraction of full lost per metre moved"},
                                           {"rotation_discharge", "double", "0.0001", "1/rad",
                                            "fraction of full lost per radian turned"},
                                           {"noise_level", "double", "0", "", "uniform noise amplitude on the reported charge"}}})
