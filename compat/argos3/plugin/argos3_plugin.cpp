// libswarmanoid_argos3: the core plugin of the ARGoS3 layer. It registers the <argos3_robot>
// actuator (compat/argos3/robot_link.h) and loads the layer (libargos3core_simulator) at
// start, so that ARGoS3 libraries find it loaded.
#include <memory>
#include <string>
#include <type_traits>

#include "compat/argos3/robot_link.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace argos::compat {
namespace {

class RobotLinkActuator final : public CRobotLink, public swarmanoid::sim::SimulatedActuator {
 public:
  void Attach(swarmanoid::sim::Entity& robot, swarmanoid::sim::Simulation& simulation,
              const swarmanoid::ConfigNode& xml) override {
    robot_ = &robot;
    simulation_ = &simulation;
    rab_data_size_ = xml.GetInRange<unsigned>("rab_data_size", 10u, 1u, 10u);
    beacon_ = robot.FindPart<swarmanoid::sim::SingleLEDPart>();
    has_beacon_ = beacon_ != nullptr && robot.Type() == "foot-bot";
    if (has_beacon_) beacon_->offset_m = swarmanoid::math::Vector3(0, 0, kArgosBeaconElevation);
  }
  void Update() override {
    if (has_beacon_) beacon_->color = beacon_color_;
  }
  void Reset() override { CRobotLink::Reset(); }
  swarmanoid::CCI_Actuator& Interface() override { return *this; }

 private:
  swarmanoid::sim::SingleLEDPart* beacon_ = nullptr;
};

// One of swarmanoid's devices under ARGoS3's element name, so that the ARGoS3 controller's device
// of that name reaches it (the layer's bridge speaks to its interface): Own(robot) names the
// registered device it stands for; everything else is that device's.
template <typename TDevice, typename TInterface>
class Alias : public TDevice {
 public:
  void Attach(swarmanoid::sim::Entity& robot, swarmanoid::sim::Simulation& simulation,
              const swarmanoid::ConfigNode& xml) override {
    constexpr bool kSensor = std::is_same_v<TDevice, swarmanoid::sim::SimulatedSensor>;
    own_ = simulation.Registry().Create<TDevice>(kSensor ? "sensor" : "actuator", Own(robot));
    own_->Attach(robot, simulation, xml);
  }
  void Update() override { own_->Update(); }
  void Reset() override { own_->Reset(); }
  TInterface& Interface() override { return own_->Interface(); }

 protected:
  virtual std::string Own(const swarmanoid::sim::Entity& robot) const = 0;

 private:
  std::unique_ptr<TDevice> own_;
};

// ARGoS3's <quadrotor_position> actuator of the eye-bot: swarmanoid's eyebot_flight (position
// targets).
class QuadRotorPositionActuator final : public Alias<swarmanoid::sim::SimulatedActuator, swarmanoid::CCI_Actuator> {
  std::string Own(const swarmanoid::sim::Entity&) const override { return "eyebot_flight:default"; }
};

// ARGoS3's generic <proximity> sensor (CCI_ProximitySensor): the robot's own ring, footbot_proximity
// on a foot-bot, epuck_proximity on an e-puck, with its defaults (the layer's bridge lays the
// readings out in ARGoS3's order).
class ProximitySensor final : public Alias<swarmanoid::sim::SimulatedSensor, swarmanoid::CCI_Sensor> {
  std::string Own(const swarmanoid::sim::Entity& robot) const override {
    return robot.Type() == "e-puck" ? "epuck_proximity:default" : "footbot_proximity:default";
  }
};

}  // namespace
}  // namespace argos::compat

SWARMANOID_REGISTER_SENSOR(argos::compat::ProximitySensor,
                           {.name = "proximity:default",
                            .short_description = "ARGoS3's generic proximity sensor: the robot's own ring under ARGoS3's name",
                            .long_description = "For ARGoS3 controllers (CCI_ProximitySensor): the foot-bot's or the "
                                                "e-puck's own proximity ring, with its defaults; the readings in "
                                                "ARGoS3's order (sensor i at (i + 0.5) * 360 / N deg CCW from the front).",
                            .author = "swarmanoid",
                            .robots = {"foot-bot", "e-puck"}})

SWARMANOID_REGISTER_ACTUATOR(argos::compat::QuadRotorPositionActuator,
                             {.name = "quadrotor_position:default",
                              .short_description = "ARGoS3's eye-bot position actuator: eyebot_flight under ARGoS3's name",
                              .long_description = "For ARGoS3 controllers (CCI_QuadRotorPositionActuator): absolute and "
                                                  "relative position and yaw targets, flown by eyebot_flight with its "
                                                  "default limits.",
                              .author = "swarmanoid",
                              .robots = {"eye-bot"}})

SWARMANOID_REGISTER_ACTUATOR(argos::compat::RobotLinkActuator,
                             {.name = "argos3_robot:default",
                              .short_description = "The ARGoS3 layer's link to the robot (added to ARGoS3 controllers)",
                              .long_description = "The translation of an ARGoS3 file adds it to every ARGoS3 controller: "
                                                  "the controller's adapter finds its robot through it, and the foot-bot's "
                                                  "ARGoS3 LED 12 drives the beacon, at ARGoS3's height (0.174 m).",
                              .author = "swarmanoid",
                              .parameters = {{"rab_data_size", "unsigned", "10", "bytes",
                                              "the range-and-bearing payload the ARGoS3 controller sees (1 to 10)"}}})
