// range_and_bearing:default (actuator and sensor) — situated communication through the
// range-and-bearing medium (<media><range_and_bearing id="rab"/></media>).
//
// The device sits on the robot's axis at half the body's height. Every tick the actuator sends
// the payload it holds (kRangeAndBearingPayloadSize bytes; zeros until set) with the robot's
// reach `range` (m); the message is heard in the next tick by every receiver within that reach
// (straight-line distance between the devices) whose line of sight to the sender no body
// crosses (check_occlusions; the two robots do not count). Each packet gives the sender's range
// (m) and bearings in the receiver's frame:
//
//            sender o                horizontal bearing: atan2(y, x) of the sender in the
//                  /|                receiver's frame (x = front, CCW)
//           range / | z              vertical bearing: atan2(z, sqrt(x^2 + y^2)), the elevation
//                /  |
//   receiver  o-----'  (x, y)
//
// The sensor drops each packet with probability packet_drop_prob and adds Gaussian noise of
// noise_std_dev (m) to each component of the sender's relative position before computing range
// and bearings, all drawn from its own stream (<robot id>/range_and_bearing). The receiver
// looks only at the medium's cells within the longest reach, so its cost grows with its
// neighbours.
#include <cmath>

#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "simulator/entity.h"
#include "simulator/media/range_and_bearing_medium.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {
namespace {

double DeviceHeight(const sim::Entity& robot) { return 0.5 * robot.body.shape.Height(); }

class RangeAndBearingActuator final : public CCI_RangeAndBearingActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    medium_ = &sim::RangeAndBearingMedium::For(simulation, xml);
    const double range = xml.GetPositive("range", 3.0);
    slot_ = medium_->AddEmitter(robot, range, DeviceHeight(robot));
  }
  void Update() override { medium_->Send(slot_, data_); }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::RangeAndBearingMedium* medium_ = nullptr;
  std::size_t slot_ = 0;
};

class RangeAndBearingSensor final : public CCI_RangeAndBearingSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    medium_ = &sim::RangeAndBearingMedium::For(simulation, xml);
    height_ = DeviceHeight(robot);
    drop_ = xml.GetInRange<double>("packet_drop_prob", 0.0, 0.0, 1.0);
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 100.0);
    check_occlusions_ = xml.Get<bool>("check_occlusions", true);
    random_ = simulation.MakeStream(robot.Id() + "/range_and_bearing");
    packets_.reserve(32);
    // What it receives, for viewers (the osmesa overlay of links).
    perception_ = &robot.FindOrAddPart<sim::PerceptionPart>();
    perception_->has_messages = true;
    perception_->messages.reserve(32);
  }

  void Update() override {
    packets_.clear();
    perception_->messages.clear();
    const sim::BodyPart& b = robot_->body;
    const math::Vector3 here = b.position + math::Vector3(0, 0, height_);
    const auto self = static_cast<std::uint32_t>(robot_->Index());
    medium_->ForEachNear(here.head<2>(), medium_->MaxRange(), [&](const sim::RangeAndBearingMedium::Message& m) {
      if (m.entity == self) return;
      const math::Vector3 d = m.position_m - here;
      if (d.squaredNorm() > m.range_m * m.range_m) return;
      if (check_occlusions_ && space_->SegmentBlocked(here, m.position_m, self, m.entity)) return;
      if (drop_ > 0 && random_.Bernoulli(drop_)) return;
      double x = b.cos_yaw * d.x() + b.sin_yaw * d.y();
      double y = -b.sin_yaw * d.x() + b.cos_yaw * d.y();
      double z = d.z();
      if (noise_std_dev_ > 0) {
        x += random_.Gaussian(0, noise_std_dev_);
        y += random_.Gaussian(0, noise_std_dev_);
        z += random_.Gaussian(0, noise_std_dev_);
      }
      const double ground = std::hypot(x, y);
      Packet p;
      p.range_m = std::sqrt(ground * ground + z * z);
      p.horizontal_bearing = math::Radians(std::atan2(y, x));
      p.vertical_bearing = math::Radians(std::atan2(z, ground));
      p.data = m.data;
      packets_.push_back(p);
      perception_->messages.push_back({p.range_m, p.horizontal_bearing, p.vertical_bearing});
    });
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  const sim::RangeAndBearingMedium* medium_ = nullptr;
  sim::PerceptionPart* perception_ = nullptr;
  double height_ = 0.0, drop_ = 0.0, noise_std_dev_ = 0.0;
  bool check_occlusions_ = true;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::RangeAndBearingActuator,
                             {.name = "range_and_bearing:default",
                              .short_description = "Broadcasts a 10-byte payload every tick (heard next tick)",
                              .author = "swarmanoid",
                              .parameters = {{"range", "double", "3", "m", "how far the messages reach"},
                                             {"medium", "string", "(auto)", "",
                                              "the <range_and_bearing> medium (default: the only one)"}}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::RangeAndBearingSensor,
                           {.name = "range_and_bearing:default",
                            .short_description = "Receives the payloads of the robots in reach, with their range and "
                                                 "bearing",
                            .long_description = "Line of sight, packet drop and position noise; messages sent in tick "
                                                "t are received in tick t + 1.",
                            .author = "swarmanoid",
                            .parameters = {{"packet_drop_prob", "double", "0", "", "probability of losing each packet"},
                                           {"noise_std_dev", "double", "0", "m",
                                            "Gaussian noise on each component of the sender's relative position"},
                                           {"check_occlusions", "bool", "true", "", "bodies between two robots block messages"},
                                           {"medium", "string", "(auto)", "",
                                            "the <range_and_bearing> medium (default: the only one)"}}})
