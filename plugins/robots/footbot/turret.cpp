// The foot-bot's turret: footbot_turret (actuator), footbot_turret_encoder and
// footbot_turret_torque (sensors).
//
// The actuator turns the turret relative to the body, at most max_speed rad/s: position
// control turns it towards the angle, speed control at the speed (clamped), passive leaves it
// free. It integrates the rotation itself in the act phase (GripperMountPart::rotation) and records
// the step of the tick (GripperMountPart::rotation_step): while the gripper holds something the
// turret cannot turn in the world, so the engine turns the body under it by minus that step
// (see kinematics2d). Noise: noise_std_dev (rad/s) of Gaussian noise on the speed of each
// tick, when the turret is driven.
//
// The encoder reads the rotation (rad, from the body's front, CCW) with Gaussian noise of
// noise_std_dev (rad). The torque sensor reads the traction and torque that the engine wrote
// (GripperMountPart::traction_n, torque_n_m), with Gaussian noise of noise_std_dev on each force
// component (N) and on the torque (N m).
#include <algorithm>

#include "common/robots/footbot/ci_footbot_turret_actuator.h"
#include "common/robots/footbot/ci_footbot_turret_torque_sensor.h"
#include "plugins/robots/footbot/footbot_entity.h"
#include "plugins/robots/footbot/footbot_parts.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::footbot {
namespace {

class TurretActuator final : public CCI_FootBotTurretActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    turret_ = &RequirePart<sim::GripperMountPart>(robot, "turret");
    turret_->max_speed_rad_s = xml.GetPositive("max_speed", kTurretMaxSpeed);
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 100.0);
    dt_ = simulation.TickLength();
    random_ = simulation.MakeStream(robot.Id() + "/footbot_turret");
  }

  void Update() override {
    const double max_step = turret_->max_speed_rad_s * dt_;
    double step = 0.0;
    switch (mode_) {
      case Mode::kOff:
        turret_->mode = sim::GripperMountPart::Mode::kPassive;
        break;
      case Mode::kPositionControl:
        turret_->mode = sim::GripperMountPart::Mode::kPositionControl;
        step = std::clamp(math::AngleDifference(rotation_, turret_->rotation).Value(), -max_step, max_step);
        break;
      case Mode::kSpeedControl:
        turret_->mode = sim::GripperMountPart::Mode::kSpeedControl;
        step = std::clamp(speed_rad_s_ * dt_, -max_step, max_step);
        break;
    }
    if (noise_std_dev_ > 0 && mode_ != Mode::kOff) step += random_.Gaussian(0, noise_std_dev_) * dt_;
    turret_->rotation = (turret_->rotation + math::Radians(step)).SignedNormalized();
    turret_->rotation_step = math::Radians(step);
  }
  void Reset() override {
    CCI_FootBotTurretActuator::Reset();
    random_.Reset();
  }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::GripperMountPart* turret_ = nullptr;
  double noise_std_dev_ = 0.0, dt_ = 0.1;
  RandomStream random_;
};

class TurretEncoderSensor final : public CCI_FootBotTurretEncoderSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    turret_ = &RequirePart<sim::GripperMountPart>(robot, "turret");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 10.0);
    random_ = simulation.MakeStream(robot.Id() + "/footbot_turret_encoder");
  }
  void Update() override {
    rotation_ = turret_->rotation;
    if (noise_std_dev_ > 0) rotation_ = (rotation_ + math::Radians(random_.Gaussian(0, noise_std_dev_))).SignedNormalized();
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::GripperMountPart* turret_ = nullptr;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

class TurretTorqueSensor final : public CCI_FootBotTurretTorqueSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    turret_ = &RequirePart<sim::GripperMountPart>(robot, "turret");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1e3);
    random_ = simulation.MakeStream(robot.Id() + "/footbot_turret_torque");
  }
  void Update() override {
    reading_.traction_n = turret_->traction_n;
    reading_.torque_n_m = turret_->torque_n_m;
    if (noise_std_dev_ > 0) {
      reading_.traction_n.x() += random_.Gaussian(0, noise_std_dev_);
      reading_.traction_n.y() += random_.Gaussian(0, noise_std_dev_);
      reading_.torque_n_m += random_.Gaussian(0, noise_std_dev_);
    }
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::GripperMountPart* turret_ = nullptr;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::footbot::TurretActuator,
                             {.name = "footbot_turret:default",
                              .short_description = "Turns the turret (and the gripper on it): passive, angle or speed",
                              .long_description = "While the gripper holds something, turning the turret turns the "
                                                  "body under it instead.",
                              .author = "swarmanoid",
                              .parameters = {{"max_speed", "double", "3", "rad/s", "fastest rotation of the turret"},
                                             {"noise_std_dev", "double", "0", "rad/s",
                                              "Gaussian noise on the rotation speed of each tick (when driven)"}},
                              .robots = {"foot-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::TurretEncoderSensor,
                           {.name = "footbot_turret_encoder:default",
                            .short_description = "The turret's rotation relative to the body (rad, CCW from the front)",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "rad", "Gaussian noise on the rotation"}},
                            .robots = {"foot-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::TurretTorqueSensor,
                           {.name = "footbot_turret_torque:default",
                            .short_description = "Traction (N, robot frame) and torque (N m) on the turret from what "
                                                 "the gripper holds",
                            .long_description = "Written by the physics engine: in kinematics2d, mass * (motion of the "
                                                "compound - own motion) / dt^2.",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "N",
                                            "Gaussian noise on each force component (N) and on the torque (N m)"}},
                            .robots = {"foot-bot"}})
