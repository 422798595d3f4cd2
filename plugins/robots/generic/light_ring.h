#pragma once
// A ring of light sensors (the foot-bot's footbot_light, the eye-bot's eyebot_light): sensor i
// faces the angle of reading i of its interface, horizontally, `height` above the robot's base.
//
// Each <light> within `range` (m, straight-line distance from the ring's centre) whose segment
// to the ring's centre no body crosses (the robot itself and the light do not count) adds to
// sensor i:
//
//                intensity                              u: unit vector to the light
//     ----------------------------- * max(0, s_i . u)   s_i: sensor i's direction
//      1 + (distance / half_distance)^2                      (horizontal)
//
// so a light of intensity 1 straight in front of a sensor, half_distance away, reads 0.5, a
// light behind a sensor reads 0 on it, a light straight above reads 0 everywhere. The sum is
// clamped to [0, 1]; with noise_level > 0 a uniform value in [-noise_level, noise_level] is
// added to each reading, clamped again. Cost: the lights (few), each with one occlusion walk.
// The lights are those of the space when the run starts (the first Update): lights the loop
// functions add count too.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::generic {

// TInterface: a CCI sensor with kNumSensors, Readings (value, angle) and readings_.
template <typename TInterface>
class LightRing : public TInterface, public sim::SimulatedSensor {
 public:
  LightRing(double height_m, std::string stream) : height_m_(height_m), stream_(std::move(stream)) {}

  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    half_distance_ = xml.GetPositive("half_distance", 1.0);
    range_ = xml.GetPositive("range", 5.0);
    check_occlusions_ = xml.Get<bool>("check_occlusions", true);
    noise_level_ = xml.GetInRange<double>("noise_level", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/" + stream_);
    for (std::size_t i = 0; i < kNum; ++i) {
      cos_[i] = this->readings_[i].angle.Cos();
      sin_[i] = this->readings_[i].angle.Sin();
    }
    lights_.clear();
    lights_known_ = false;
  }

  void Update() override {
    if (!lights_known_) {
      for (sim::Entity* light : space_->Lights()) lights_.push_back({light, light->FindPart<sim::LightPart>()});
      lights_known_ = true;
    }
    std::array<double, kNum> sum{};
    const sim::BodyPart& b = robot_->body;
    const math::Vector3 origin = b.position + math::Vector3(0, 0, height_m_);
    const auto self = static_cast<std::uint32_t>(robot_->Index());
    const double inverse_half = 1.0 / half_distance_;
    for (const Light& light : lights_) {
      if (light.part->intensity <= 0) continue;
      const math::Vector3 to = light.entity->body.position - origin;
      const double distance = to.norm();
      if (distance > range_ || distance < 1e-9) continue;
      if (check_occlusions_ && space_->SegmentBlocked(origin, light.entity->body.position, self,
                                                      static_cast<std::uint32_t>(light.entity->Index())))
        continue;
      // The direction to the light in the robot's frame.
      const math::Vector3 u = to / distance;
      const double ux = b.cos_yaw * u.x() + b.sin_yaw * u.y();
      const double uy = -b.sin_yaw * u.x() + b.cos_yaw * u.y();
      const double q = distance * inverse_half;
      const double k = light.part->intensity / (1.0 + q * q);
      for (std::size_t i = 0; i < kNum; ++i) {
        const double facing = cos_[i] * ux + sin_[i] * uy;
        if (facing > 0) sum[i] += k * facing;
      }
    }
    for (std::size_t i = 0; i < kNum; ++i) {
      double v = std::min(sum[i], 1.0);
      if (noise_level_ > 0) v = std::clamp(v + random_.Uniform(-noise_level_, noise_level_), 0.0, 1.0);
      this->readings_[i].value = v;
    }
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  static constexpr std::size_t kNum = TInterface::kNumSensors;
  struct Light {
    const sim::Entity* entity;
    const sim::LightPart* part;
  };
  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  double height_m_;
  std::string stream_;
  double half_distance_ = 1.0, range_ = 5.0, noise_level_ = 0.0;
  bool check_occlusions_ = true;
  bool lights_known_ = false;
  RandomStream random_;
  std::array<double, kNum> cos_{}, sin_{};
  std::vector<Light> lights_;
};

// The parameters both rings take, for their registrations.
#define SWARMANOID_LIGHT_RING_PARAMETERS                                                                       \
  {{"half_distance", "double", "1", "m", "distance at which a light of intensity 1 straight ahead reads 0.5"}, \
   {"range", "double", "5", "m", "lights farther than this are not sensed"},                                   \
   {"check_occlusions", "bool", "true", "", "bodies between a light and the robot hide it"},                   \
   {"noise_level", "double", "0", "", "uniform noise amplitude added to each reading"}}

}  // namespace swarmanoid::plugins::generic
