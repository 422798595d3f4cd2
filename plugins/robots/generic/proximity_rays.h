#pragma once
// A ring of infrared proximity sensors as rays cast outwards from the rim of a round body, one
// per sensor, each `range` metres long, against every body near the robot: one neighbour query
// per robot per tick, then cheap ray tests against the few candidates. Reading = 1 - d / range,
// 0 when nothing is hit; with noise_level > 0 a uniform value in [-noise_level, noise_level] is
// added, clamped to [0, 1], from the device's stream ("<robot id>/<device>"). The rays are also
// the robot's PerceptionPart's, for viewers. The foot-bot's and the e-puck's proximity sensors
// are this ring with their own sensor angles.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "common/math/angles.h"
#include "common/utility/random.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"
#include "simulator/space.h"

namespace swarmanoid::plugins {

class ProximityRays {
 public:
  // `angles`: each sensor's direction (rad, CCW from the front); the rays are drawn at
  // `drawn_height_m` above the base. Reads `range` (m, default `default_range_m`) and
  // `noise_level` from the device's element.
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml, const std::string& device,
              const std::vector<math::Radians>& angles, double default_range_m, double drawn_height_m) {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    range_ = xml.GetPositive("range", default_range_m);
    noise_level_ = xml.GetInRange<double>("noise_level", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/" + device);
    Directions(angles, cos_, sin_);
    values_.assign(angles.size(), 0.0);
    candidates_.reserve(16);
    perception_ = &robot.FindOrAddPart<sim::PerceptionPart>();
    first_ray_ = perception_->rays.size();
    perception_->rays.reserve(first_ray_ + angles.size());
    for (const math::Radians& angle : angles)
      perception_->rays.push_back({angle, robot.body.shape.radius, drawn_height_m, range_});
  }

  // Each angle's cosine and sine. Every robot of a kind has the same ring, and a load or a reset
  // attaches thousands: the last ring's are kept (per thread) and copied when the angles are the
  // same, bit for bit the values computed.
  static void Directions(const std::vector<math::Radians>& angles, std::vector<double>& cos, std::vector<double>& sin) {
    thread_local std::vector<std::uint64_t> last_angles;  // the angles' bits
    thread_local std::vector<double> last_cos, last_sin;
    bool same = last_angles.size() == angles.size();
    for (std::size_t i = 0; same && i < angles.size(); ++i)
      same = last_angles[i] == std::bit_cast<std::uint64_t>(angles[i].Value());
    if (!same) {
      last_angles.resize(angles.size());
      last_cos.resize(angles.size());
      last_sin.resize(angles.size());
      for (std::size_t i = 0; i < angles.size(); ++i) {
        last_angles[i] = std::bit_cast<std::uint64_t>(angles[i].Value());
        last_cos[i] = angles[i].Cos();
        last_sin[i] = angles[i].Sin();
      }
    }
    cos = last_cos;
    sin = last_sin;
  }

  // The sense phase: casts every ray (Value(i) is then sensor i's reading).
  void Cast() {
    const sim::BodyPart& body = robot_->body;
    const math::Vector2 center = body.position.head<2>();
    const double radius = body.shape.radius;
    candidates_.clear();
    space_->GatherNear(center, radius + range_, candidates_);
    const auto self = static_cast<std::uint32_t>(robot_->Index());
    // Keep only the others.
    std::size_t n = 0;
    for (std::uint32_t c : candidates_)
      if (space_->Body(c).entity != self) candidates_[n++] = c;
    candidates_.resize(n);

    const double cy = body.cos_yaw, sy = body.sin_yaw;
    for (std::size_t i = 0; i < values_.size(); ++i) {
      double best = range_;
      if (n != 0) {
        const math::Vector2 dir(cy * cos_[i] - sy * sin_[i], sy * cos_[i] + cy * sin_[i]);
        const math::Vector2 origin = center + radius * dir;
        for (std::uint32_t c : candidates_) {
          const double t = sim::Space::RayHits(space_->Body(c), origin, dir);
          if (t < best) best = t;
        }
      }
      double value = best < range_ ? 1.0 - best / range_ : 0.0;
      if (noise_level_ > 0) value = std::clamp(value + random_.Uniform(-noise_level_, noise_level_), 0.0, 1.0);
      values_[i] = value;
      perception_->rays[first_ray_ + i].value = value;
    }
  }

  double Value(std::size_t i) const { return values_[i]; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  sim::PerceptionPart* perception_ = nullptr;
  std::size_t first_ray_ = 0;  // this ring's first ray in the perception part
  double range_ = 0.1;
  double noise_level_ = 0.0;
  RandomStream random_;
  std::vector<double> cos_, sin_, values_;
  std::vector<std::uint32_t> candidates_;
};

}  // namespace swarmanoid::plugins
