#pragma once
// The LED medium (<media><led id="leds" cell="1"/></media>): every lit LED of the arena — robots'
// LED rings, single LEDs (SingleLEDPart: a foot-bot's beacon), lights (<light>, a one-LED
// entity) — with its position and colour as of the end of the last tick, in a grid on the
// ground plane. Cameras ask for the LEDs within their reach and so cost what their
// neighbourhood costs, not what the swarm costs.
//
// An LED that is off (black) emits nothing and is not in the medium. An LED's position is its
// body-frame offset turned by the body's yaw (tilts of flying bodies are not applied).
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/control_interface/ci_colored_blob.h"
#include "common/math/vectors.h"
#include "common/utility/color.h"
#include "common/utility/random.h"
#include "simulator/media/medium.h"
#include "simulator/media/point_grid.h"

namespace swarmanoid::sim {

class Entity;
struct SingleLEDPart;
struct LEDRingPart;

class LEDMedium final : public Medium {
 public:
  struct LED {
    math::Vector3 position_m;  // m, arena frame
    Color color;
    std::uint32_t entity = 0;  // index in Space::Entities() of the body carrying it
  };

  const char* Kind() const override { return "led"; }
  void Init(const ConfigNode& xml, Simulation& simulation) override;
  void EntityAdded(const Entity& entity) override;
  void Update() override;

  // The medium a camera uses (its `medium` attribute, or the only LED medium).
  static LEDMedium& For(Simulation& simulation, const ConfigNode& device_xml);

  // Calls f(const LED&) for every LED whose ground projection is within `radius_m` of
  // `center_m` (inclusive), in a fixed order.
  template <typename F>
  void ForEachNear(const math::Vector2& center_m, double radius_m, F&& f) const {
    const double r2 = radius_m * radius_m;
    grid_.ForEachCandidate(center_m, radius_m, [&](std::uint32_t i) {
      if ((points_[i] - center_m).squaredNorm() <= r2) f(leds_[i]);
    });
  }
  const std::vector<LED>& LEDs() const { return leds_; }

  // `led` as the blob cameras report it: its colour, and its angle and ground distance in the
  // frame at `origin` turned by the heading whose cosine and sine are `c` and `s`; with
  // `noise_std_dev` > 0, Gaussian noise (m) on its x then its y, drawn from `random`.
  static ColoredBlob Blob(const LED& led, const math::Vector3& origin, double c, double s,
                          double noise_std_dev, RandomStream& random) {
    const double rx = led.position_m.x() - origin.x(), ry = led.position_m.y() - origin.y();
    double x = c * rx + s * ry, y = -s * rx + c * ry;
    if (noise_std_dev > 0) {
      x += random.Gaussian(0, noise_std_dev);
      y += random.Gaussian(0, noise_std_dev);
    }
    return {led.color, math::Radians(std::atan2(y, x)), std::hypot(x, y)};
  }
  // The highest lit LED (m), -infinity when none is lit: bounds the reach of upward cameras.
  double MaxHeight() const { return max_height_m_; }

 private:
  struct Source {
    const Entity* entity;
    const LEDRingPart* ring;   // may be null
    const SingleLEDPart* single;  // may be null
  };
  std::vector<Source> sources_;
  std::vector<LED> leds_;
  std::vector<math::Vector2> points_;  // ground projections of leds_
  double max_height_m_ = 0.0;
  PointGrid grid_;
};

}  // namespace swarmanoid::sim
