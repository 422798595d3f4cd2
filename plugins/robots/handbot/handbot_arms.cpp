// The hand-bot's joints: handbot_arms:default (actuator and sensor) and
// handbot_grippers:default (actuator).
//
// The actuators move each joint towards its command at the joint's speed, within its limits
// (handbot_entity.h): the head turns both arms about the body's axis, each arm opens
// (aperture) and extends; each gripper turns about its arm's axis and opens its jaws. The
// sensor reads where the joints are, with optional Gaussian noise (rad, and m for the
// extensions) drawn from its own stream.
#include <algorithm>

#include "common/robots/handbot/ci_handbot_arms_actuator.h"
#include "common/robots/handbot/ci_handbot_grippers_actuator.h"
#include "plugins/robots/handbot/handbot_entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::handbot {
namespace {

// One step of a joint towards its target, at most `max_step`, within [lo, hi].
double Approach(double current, double target, double max_step, double lo, double hi) {
  target = std::clamp(target, lo, hi);
  return current + std::clamp(target - current, -max_step, max_step);
}

class ArmsActuator final : public CCI_HandBotArmsActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode&) override {
    joints_ = &RequirePart<JointsPart>(robot, "handbot_arms");
    dt_ = simulation.TickLength();
    // Start from where the joints are.
    head_rotation_ = joints_->head_rotation;
    left_aperture_ = joints_->aperture[0];
    right_aperture_ = joints_->aperture[1];
    left_extension_m_ = joints_->extension_m[0];
    right_extension_m_ = joints_->extension_m[1];
  }
  void Update() override {
    JointsPart& j = *joints_;
    j.head_rotation = math::Radians(Approach(j.head_rotation.Value(), head_rotation_.SignedNormalized().Value(),
                                             kHeadSpeed * dt_, -kMaxHeadRotation, kMaxHeadRotation));
    const math::Radians apertures[2] = {left_aperture_, right_aperture_};
    const double extensions[2] = {left_extension_m_, right_extension_m_};
    for (int s = 0; s < 2; ++s) {
      j.aperture[s] = math::Radians(
          Approach(j.aperture[s].Value(), apertures[s].Value(), kApertureSpeed * dt_, 0.0, kMaxAperture));
      j.extension_m[s] = Approach(j.extension_m[s], extensions[s], kExtensionSpeed * dt_, 0.0, kMaxExtension);
    }
  }
  void Reset() override { CCI_HandBotArmsActuator::Reset(); }
  CCI_Actuator& Interface() override { return *this; }

 private:
  JointsPart* joints_ = nullptr;
  double dt_ = 0.1;
};

class ArmsSensor final : public CCI_HandBotArmsSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    joints_ = &RequirePart<JointsPart>(robot, "handbot_arms");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/handbot_arms");
  }
  void Update() override {
    const JointsPart& j = *joints_;
    auto noisy = [&](double v) { return noise_std_dev_ > 0 ? v + random_.Gaussian(0, noise_std_dev_) : v; };
    reading_.head_rotation = math::Radians(noisy(j.head_rotation.Value()));
    reading_.left_aperture = math::Radians(noisy(j.aperture[0].Value()));
    reading_.right_aperture = math::Radians(noisy(j.aperture[1].Value()));
    reading_.left_extension_m = noisy(j.extension_m[0]);
    reading_.right_extension_m = noisy(j.extension_m[1]);
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const JointsPart* joints_ = nullptr;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

class GrippersActuator final : public CCI_HandBotGrippersActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode&) override {
    joints_ = &RequirePart<JointsPart>(robot, "handbot_grippers");
    dt_ = simulation.TickLength();
    for (int s = 0; s < 2; ++s) commands_[s] = {joints_->gripper_rotation[s], joints_->gripper_aperture[s]};
  }
  void Update() override {
    JointsPart& j = *joints_;
    for (int s = 0; s < 2; ++s) {
      j.gripper_rotation[s] = math::Radians(Approach(j.gripper_rotation[s].Value(),
                                                     commands_[s].rotation.SignedNormalized().Value(),
                                                     kGripperRotationSpeed * dt_, -math::kPi, math::kPi));
      j.gripper_aperture[s] = math::Radians(Approach(j.gripper_aperture[s].Value(), commands_[s].aperture.Value(),
                                                     kGripperApertureSpeed * dt_, 0.0, math::kPi / 2));
    }
  }
  void Reset() override { CCI_HandBotGrippersActuator::Reset(); }
  CCI_Actuator& Interface() override { return *this; }

 private:
  JointsPart* joints_ = nullptr;
  double dt_ = 0.1;
};

}  // namespace
}  // namespace swarmanoid::plugins::handbot

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::handbot::ArmsActuator,
                             {.name = "handbot_arms:default",
                              .short_description = "Turns the head (both arms), opens and extends each arm",
                              .long_description = "Head within +-pi rad at 1 rad/s, apertures in [0, pi/2] at 1 rad/s, "
                                                  "extensions in [0, 0.12] m at 0.05 m/s.",
                              .author = "swarmanoid",
                              .robots = {"hand-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::handbot::ArmsSensor,
                           {.name = "handbot_arms:default",
                            .short_description = "Where the head and the arms are (encoders)",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "rad or m",
                                            "Gaussian noise on each joint's reading"}},
                            .robots = {"hand-bot"}})
SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::handbot::GrippersActuator,
                             {.name = "handbot_grippers:default",
                              .short_description = "Turns each gripper about its arm and opens its jaws",
                              .long_description = "Rotation within +-pi rad, aperture in [0, pi/2] (0 closed), both "
                                                  "at 2 rad/s.",
                              .author = "swarmanoid",
                              .robots = {"hand-bot"}})
