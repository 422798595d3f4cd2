// eyebot_distance_scanner:default (actuator and sensor) — the omnidirectional distance scanner.
//
//   top view               Two infrared triangulation sensors face opposite ways on a turntable
//        ^ sensor 0        at kScannerHeight above the base. On, the table turns at `rpm`
//        |                 (actuator); each tick the sensor reports, for both sensors, one
//   ----(o)----            reading every `resolution` degrees of what it swept since the last
//        |                 tick (at most 16 per sensor): its angle from the eye-bot's front and
//        v sensor 1        the distance from the axis to the first body along a horizontal ray,
//                          if within [min_range, max_range]; kNoObstacle otherwise (triangulation
// sensors give nothing reliable nearer than their minimum). Bodies above or below the scanner's
// plane are not seen. Noise: Gaussian (m) on each distance. Off, the scanner reports nothing.
#include <algorithm>
#include <cmath>

#include "common/robots/eyebot/ci_eyebot_distance_scanner_sensor.h"
#include "plugins/robots/eyebot/eyebot_entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::eyebot {
namespace {

constexpr int kMaxPerSensor = 16;

class ScannerActuator final : public CCI_EyeBotDistanceScannerActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation&, const ConfigNode& xml) override {
    scanner_ = &RequirePart<ScannerPart>(robot, "eyebot_distance_scanner");
    rpm_ = xml.GetInRange<double>("rpm", 60.0, -600.0, 600.0);
    enabled_ = xml.Get<bool>("enabled", false);
  }
  void Update() override {
    scanner_->enabled = enabled_;
    scanner_->rpm = std::clamp(rpm_, -600.0, 600.0);
  }
  CCI_Actuator& Interface() override { return *this; }

 private:
  ScannerPart* scanner_ = nullptr;
};

class ScannerSensor final : public CCI_EyeBotDistanceScannerSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    scanner_ = &RequirePart<ScannerPart>(robot, "eyebot_distance_scanner");
    dt_ = simulation.TickLength();
    min_range_ = xml.GetPositive("min_range", 0.15);
    max_range_ = xml.GetPositive("max_range", 1.5);
    if (min_range_ >= max_range_) xml.Fail("expected min_range < max_range", "max_range");
    resolution_ = math::Radians(math::Degrees(xml.GetInRange<double>("resolution", 10.0, 0.1, 180.0))).Value();
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 10.0);
    random_ = simulation.MakeStream(robot.Id() + "/eyebot_distance_scanner");
    readings_.reserve(2 * kMaxPerSensor);
  }

  void Update() override {
    readings_.clear();
    ScannerPart& s = *scanner_;
    if (!s.enabled) return;
    const double sweep = math::kTwoPi * s.rpm / 60.0 * dt_;
    const int n = std::clamp(static_cast<int>(std::ceil(std::abs(sweep) / resolution_)), 1, kMaxPerSensor);
    const sim::BodyPart& b = robot_->body;
    const math::Vector3 origin = b.position + math::Vector3(0, 0, kScannerHeight);
    const auto self = static_cast<std::uint32_t>(robot_->Index());
    for (int k = 0; k < n; ++k) {
      const math::Radians a = s.angle + math::Radians(sweep * (k + 1) / n);
      for (int sensor = 0; sensor < 2; ++sensor) {
        const math::Radians local = (a + math::Radians(sensor * math::kPi)).SignedNormalized();
        const math::Radians world = b.yaw + local;
        const math::Vector3 dir(world.Cos(), world.Sin(), 0.0);
        double d = space_->CastRay3D(origin, dir, max_range_, self);
        if (noise_std_dev_ > 0 && d <= max_range_) d += random_.Gaussian(0, noise_std_dev_);
        readings_.push_back({local, d >= min_range_ && d <= max_range_ ? d : kNoObstacle});
      }
    }
    s.angle = (s.angle + math::Radians(sweep)).SignedNormalized();
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  ScannerPart* scanner_ = nullptr;
  double dt_ = 0.1, min_range_ = 0.15, max_range_ = 1.5, resolution_ = 0.17;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins::eyebot

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::eyebot::ScannerActuator,
                             {.name = "eyebot_distance_scanner:default",
                              .short_description = "Turns the distance scanner's table on or off, at a speed",
                              .author = "swarmanoid",
                              .parameters = {{"rpm", "double", "60", "1/min", "rotation speed at the start"},
                                             {"enabled", "bool", "false", "", "whether it turns from the start"}},
                              .robots = {"eye-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::eyebot::ScannerSensor,
                           {.name = "eyebot_distance_scanner:default",
                            .short_description = "Two opposite rotating infrared distance sensors (horizontal)",
                            .long_description = "Readings of what both sensors swept during the last tick: angle from "
                                                "the front and distance from the axis, or kNoObstacle.",
                            .author = "swarmanoid",
                            .parameters = {{"min_range", "double", "0.15", "m", "nearest reliable distance"},
                                           {"max_range", "double", "1.5", "m", "farthest distance"},
                                           {"resolution", "double", "10", "deg", "angle between two readings"},
                                           {"noise_std_dev", "double", "0", "m", "Gaussian noise on each distance"}},
                            .robots = {"eye-bot"}})
