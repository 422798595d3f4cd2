#pragma once
// The layer's link from an ARGoS3 controller to its robot: the actuator <argos3_robot> that
// the translation pass (simulator/compat_xml.cpp) adds to every ARGoS3 controller. Through it
// the controller's adapter knows its robot and simulation, the range-and-bearing payload size
// (the robots' rab_data_size), and drives what ARGoS3 numbers as an LED but swarmanoid models
// as a part of its own: the foot-bot's beacon, ARGoS3's LED 12, placed at ARGoS3's height
// (0.174 m, under the omnidirectional camera, which sees it).
#include "common/control_interface/ci_sensor.h"
#include "common/utility/color.h"

namespace swarmanoid::sim {
class Entity;
class Simulation;
}  // namespace swarmanoid::sim

namespace argos::compat {

inline constexpr double kArgosBeaconElevation = 0.174;  // m above the base, ARGoS3's foot-bot

class CRobotLink : public swarmanoid::CCI_Actuator {
 public:
  ~CRobotLink() override;
  swarmanoid::sim::Entity* Robot() const { return robot_; }
  swarmanoid::sim::Simulation* Simulation() const { return simulation_; }
  // Bytes of the range-and-bearing payload (1..10).
  unsigned RabDataSize() const { return rab_data_size_; }
  bool HasBeacon() const { return has_beacon_; }
  void SetBeacon(const swarmanoid::Color& c_color) { beacon_color_ = c_color; }
  void Reset() override { beacon_color_ = swarmanoid::Color::Black(); }

 protected:
  swarmanoid::sim::Entity* robot_ = nullptr;
  swarmanoid::sim::Simulation* simulation_ = nullptr;
  unsigned rab_data_size_ = 10;
  bool has_beacon_ = false;
  swarmanoid::Color beacon_color_ = swarmanoid::Color::Black();
};

}  // namespace argos::compat
