// The eye-bot's flight devices, all on its FlightPart (which the pointmass3d engine flies):
//
//   eyebot_flight:default (actuator)        target position or velocity, and yaw; the limits
//                                           of the stability model (max_speed, ...)
//   eyebot_attitude:default (sensor)        roll, pitch (the tilt that makes the current
//                                           acceleration) and yaw, with Gaussian noise (rad)
//   eyebot_altitude:default (sensor)        height of the base above the floor, noise (m)
//   eyebot_ceiling_attachment:default       actuator: the magnet on or off (on: the eye-bot
//                                           rises to the ceiling and hangs there); sensor:
//                                           whether it hangs from the ceiling
//   eyebot_rgb_light:default (actuator)     the colour of the bottom light (LED 0)
#include <algorithm>

#include "common/robots/eyebot/ci_eyebot_attitude_sensor.h"
#include "common/robots/eyebot/ci_eyebot_ceiling_attachment.h"
#include "common/robots/eyebot/ci_eyebot_flight_actuator.h"
#include "common/robots/eyebot/ci_eyebot_rgb_light_actuator.h"
#include "plugins/robots/eyebot/eyebot_entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::eyebot {
namespace {

class FlightActuator final : public CCI_EyeBotFlightActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation&, const ConfigNode& xml) override {
    flight_ = &RequirePart<sim::FlightPart>(robot, "eyebot_flight");
    flight_->max_speed_m_s = xml.GetPositive("max_speed", 1.0);
    flight_->max_acceleration_m_s2 = xml.GetPositive("max_acceleration", 2.0);
    flight_->max_yaw_rate_rad_s = xml.GetPositive("max_yaw_rate", 1.5);
    // Hover where it is until told otherwise.
    target_position_m_ = robot.body.position;
    target_yaw_ = robot.body.yaw;
    mode_ = Mode::kPosition;
  }
  void Update() override {
    sim::FlightPart& f = *flight_;
    f.mode = mode_ == Mode::kPosition ? sim::FlightPart::Mode::kPosition : sim::FlightPart::Mode::kVelocity;
    f.target_position_m = target_position_m_;
    f.target_velocity_m_s = target_velocity_m_s_;
    f.target_yaw = target_yaw_;
  }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::FlightPart* flight_ = nullptr;
};

class AttitudeSensor final : public CCI_EyeBotAttitudeSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    flight_ = &RequirePart<sim::FlightPart>(robot, "eyebot_attitude");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/eyebot_attitude");
  }
  void Update() override {
    auto noisy = [&](math::Radians a) {
      return noise_std_dev_ > 0 ? math::Radians(a.Value() + random_.Gaussian(0, noise_std_dev_)).SignedNormalized() : a;
    };
    reading_.roll = noisy(flight_->roll);
    reading_.pitch = noisy(flight_->pitch);
    reading_.yaw = noisy(robot_->body.yaw);
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::FlightPart* flight_ = nullptr;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

class AltitudeSensor final : public CCI_EyeBotAltitudeSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    floor_z_ = simulation.GetSpace().FloorZ();
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 10.0);
    random_ = simulation.MakeStream(robot.Id() + "/eyebot_altitude");
  }
  void Update() override {
    double h = robot_->body.position.z() - floor_z_;
    if (noise_std_dev_ > 0) h = std::max(0.0, h + random_.Gaussian(0, noise_std_dev_));
    altitude_m_ = h;
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  double floor_z_ = 0.0;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

class CeilingAttachmentActuator final : public CCI_EyeBotCeilingAttachmentActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation&, const ConfigNode&) override {
    flight_ = &RequirePart<sim::FlightPart>(robot, "eyebot_ceiling_attachment");
  }
  void Update() override { flight_->attach_to_ceiling = attach_; }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::FlightPart* flight_ = nullptr;
};

class CeilingAttachmentSensor final : public CCI_EyeBotCeilingAttachmentSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation&, const ConfigNode&) override {
    flight_ = &RequirePart<sim::FlightPart>(robot, "eyebot_ceiling_attachment");
  }
  void Update() override { attached_ = flight_->attached_to_ceiling; }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::FlightPart* flight_ = nullptr;
};

class RGBLightActuator final : public CCI_EyeBotRGBLightActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation&, const ConfigNode& xml) override {
    if (!robot.leds || robot.leds->leds.empty()) throw InputError("the " + robot.Type() + " has no RGB light");
    led_ = &robot.leds->leds[0];
    color_ = xml.Get<Color>("color", led_->color);
  }
  void Update() override { led_->color = color_; }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::LEDRingPart::LED* led_ = nullptr;
};

}  // namespace
}  // namespace swarmanoid::plugins::eyebot

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::eyebot::FlightActuator,
                             {.name = "eyebot_flight:default",
                              .short_description = "Flies the eye-bot to a target position (or at a target velocity) "
                                                   "and yaw",
                              .long_description = "The pointmass3d engine's stability model flies it within the "
                                                  "limits given here.",
                              .author = "swarmanoid",
                              .parameters = {{"max_speed", "double", "1", "m/s", "fastest flight"},
                                             {"max_acceleration", "double", "2", "m/s^2", "strongest acceleration"},
                                             {"max_yaw_rate", "double", "1.5", "rad/s", "fastest turn"}},
                              .robots = {"eye-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::eyebot::AttitudeSensor,
                           {.name = "eyebot_attitude:default",
                            .short_description = "Roll, pitch and yaw of the eye-bot",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "rad", "Gaussian noise on each angle"}},
                            .robots = {"eye-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::eyebot::AltitudeSensor,
                           {.name = "eyebot_altitude:default",
                            .short_description = "Height of the eye-bot's base above the floor",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "m", "Gaussian noise on the height"}},
                            .robots = {"eye-bot"}})
SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::eyebot::CeilingAttachmentActuator,
                             {.name = "eyebot_ceiling_attachment:default",
                              .short_description = "The ceiling magnet: on, the eye-bot rises and hangs from the "
                                                   "ceiling; off, it flies again",
                              .author = "swarmanoid",
                              .robots = {"eye-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::eyebot::CeilingAttachmentSensor,
                           {.name = "eyebot_ceiling_attachment:default",
                            .short_description = "Whether the eye-bot hangs from the ceiling",
                            .author = "swarmanoid",
                            .robots = {"eye-bot"}})
SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::eyebot::RGBLightActuator,
                             {.name = "eyebot_rgb_light:default",
                              .short_description = "The colour of the bottom RGB light (LED 0, seen from below)",
                              .author = "swarmanoid",
                              .parameters = {{"color", "color", "black", "", "colour at the start"}},
                              .robots = {"eye-bot"}})
