// footbot_distance_scanner:default — the rotating long-range infrared scanner: a platform on
// top of the robot carrying two short-range sensors (platform angles 0 and pi, 0.04-0.30 m)
// and two long-range ones (pi/2 and 3 pi/2, 0.20-1.50 m), seen from above:
//
//                 long (pi/2)
//                     |
//     short (pi) -----o----- short (0)     the whole cross turns with the platform
//                     |
//                long (3 pi/2)
//
// The actuator drives the platform: off (no readings), speed control (rpm, clamped to
// max_rpm), or position control (turns to the angle at max_rpm); it starts off, or turning at
// `rpm` when the XML gives it. It records the platform's
// sweep of the tick; in the next sense phase the sensor takes samples_per_tick samples evenly
// over that sweep (one at its end in position control), each sample one ray per sensor from
// the robot's axis, in the plane, against the bodies of the ground layer. A hit within a
// sensor's range gives its distance from the axis (a hit nearer than the minimum reads the
// minimum: the sensor saturates), anything else kNoObstacle. Noise: noise_std_dev (m) of
// Gaussian noise on each distance measured, clamped to the sensor's range; the actuator's
// noise_std_dev (rpm) perturbs the speed of each tick.
#include <algorithm>
#include <cmath>

#include "common/robots/footbot/ci_footbot_distance_scanner_actuator.h"
#include "common/robots/footbot/ci_footbot_distance_scanner_sensor.h"
#include "plugins/robots/footbot/footbot_entity.h"
#include "plugins/robots/footbot/footbot_parts.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::footbot {
namespace {

using Mode = CCI_FootBotDistanceScannerActuator::Mode;

class DistanceScannerSensor final : public CCI_FootBotDistanceScannerSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    platform_ = &RequirePart<DistanceScannerPart>(robot, "distance scanner");
    samples_ = xml.GetInRange<unsigned>("samples_per_tick", 1u, 1u, 64u);
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 10.0);
    random_ = simulation.MakeStream(robot.Id() + "/footbot_distance_scanner");
    short_range_.reserve(2 * samples_);
    long_range_.reserve(2 * samples_);
  }

  void Update() override {
    short_range_.clear();
    long_range_.clear();
    if (platform_->mode == Mode::kOff) return;
    const unsigned n = platform_->mode == Mode::kPositionControl ? 1 : samples_;
    const double sweep = platform_->angle_end - platform_->angle_start;
    for (unsigned k = 0; k < n; ++k) {
      const double platform = n == 1 ? platform_->angle_end : platform_->angle_start + sweep * (k + 1) / n;
      for (int j = 0; j < 4; ++j) {
        const bool is_short = j % 2 == 0;
        const math::Radians angle = math::Radians(platform + j * 0.5 * math::kPi).SignedNormalized();
        const double d = Measure(angle, is_short ? kScannerShortMin : kScannerLongMin,
                                 is_short ? kScannerShortMax : kScannerLongMax);
        (is_short ? short_range_ : long_range_).push_back({angle, d});
      }
    }
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  // One ray from the robot's axis at `angle` (robot frame).
  double Measure(math::Radians angle, double min, double max) {
    const sim::BodyPart& b = robot_->body;
    const double c = angle.Cos(), s = angle.Sin();
    const math::Vector2 direction(b.cos_yaw * c - b.sin_yaw * s, b.sin_yaw * c + b.cos_yaw * s);
    const double t = space_->CastRay(b.position.head<2>(), direction, max, static_cast<std::uint32_t>(robot_->Index()));
    if (!(t <= max)) return kNoObstacle;
    double d = std::max(t, min);
    if (noise_std_dev_ > 0) d = std::clamp(d + random_.Gaussian(0, noise_std_dev_), min, max);
    return d;
  }

  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  const DistanceScannerPart* platform_ = nullptr;
  unsigned samples_ = 1;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

class DistanceScannerActuator final : public CCI_FootBotDistanceScannerActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    platform_ = &RequirePart<DistanceScannerPart>(robot, "distance scanner");
    max_rpm_ = xml.GetPositive("max_rpm", 120.0);
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1e4);
    dt_ = simulation.TickLength();
    random_ = simulation.MakeStream(robot.Id() + "/footbot_distance_scanner_actuator");
    // A platform turning from the start (benchmarks, controllers that never touch it).
    if (xml.Has("rpm")) SetRPM(xml.GetInRange<double>("rpm", 0.0, -max_rpm_, max_rpm_));
  }

  void Update() override {
    // Start this tick's sweep where the last one ended (normalised, so angles stay small).
    const double start = math::Radians(platform_->angle_end).SignedNormalized().Value();
    const double max_step = max_rpm_ * math::kTwoPi / 60.0 * dt_;
    double step = 0.0;
    if (mode_ == Mode::kSpeedControl) {
      double rpm = std::clamp(rpm_, -max_rpm_, max_rpm_);
      if (noise_std_dev_ > 0) rpm += random_.Gaussian(0, noise_std_dev_);
      step = rpm * math::kTwoPi / 60.0 * dt_;
    } else if (mode_ == Mode::kPositionControl) {
      const double to_go = math::AngleDifference(angle_, math::Radians(start)).Value();
      step = std::clamp(to_go, -max_step, max_step);
    }
    platform_->mode = mode_;
    platform_->angle_start = start;
    platform_->angle_end = start + step;
  }
  void Reset() override {
    CCI_FootBotDistanceScannerActuator::Reset();
    random_.Reset();
  }
  CCI_Actuator& Interface() override { return *this; }

 private:
  DistanceScannerPart* platform_ = nullptr;
  double max_rpm_ = 120.0, noise_std_dev_ = 0.0, dt_ = 0.1;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::DistanceScannerSensor,
                           {.name = "footbot_distance_scanner:default",
                            .short_description = "The rotating distance scanner: short (0.04-0.30 m) and long "
                                                 "(0.20-1.50 m) range readings swept this tick",
                            .long_description = "Needs the footbot_distance_scanner actuator to turn it on; readings "
                                                "are keyed by the angle each sensor faced (robot frame).",
                            .author = "swarmanoid",
                            .parameters = {{"samples_per_tick", "int", "1", "",
                                            "samples per sensor spread over the tick's sweep (speed control)"},
                                           {"noise_std_dev", "double", "0", "m", "Gaussian noise on each distance"}},
                            .robots = {"foot-bot"}})
SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::footbot::DistanceScannerActuator,
                             {.name = "footbot_distance_scanner:default",
                              .short_description = "Turns the distance scanner's platform: off, rpm or an angle",
                              .author = "swarmanoid",
                              .parameters = {{"max_rpm", "double", "120", "rpm", "fastest rotation of the platform"},
                                             {"rpm", "double", "(off)", "rpm",
                                              "turn at this speed from the start (until the controller says otherwise)"},
                                             {"noise_std_dev", "double", "0", "rpm",
                                              "Gaussian noise on the rotation speed of each tick"}},
                              .robots = {"foot-bot"}})
