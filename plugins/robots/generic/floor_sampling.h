#pragma once
// Ground sensors' common part: the floor's colour under a point of the robot as a grey level,
// 0 black .. 1 white, from the <floor> entity:
//   grey = (0.299 R + 0.587 G + 0.114 B) / 255, computed as (299 R + 587 G + 114 B) / 255000
// so that black is exactly 0 and white exactly 1. The foot-bot's and the e-puck's ground
// sensors sample it at their own offsets.
#include <algorithm>
#include <array>
#include <cstddef>

#include "common/utility/color.h"
#include "common/utility/errors.h"
#include "common/utility/random.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {

inline double GreyLevel(Color c) { return static_cast<double>(299 * c.r + 587 * c.g + 114 * c.b) / 255000.0; }

// The arena's floor; an InputError saying how to add one when it has none.
inline const sim::FloorPart& RequireFloor(const sim::Simulation& simulation) {
  const sim::FloorPart* floor = simulation.GetSpace().Floor();
  if (!floor)
    throw InputError("a ground sensor needs a floor: add <floor id=\"floor\" source=\"color\" color=\"white\"/> "
                     "(or an image or a pattern) to <arena>");
  return *floor;
}

// Samples the floor under each reading's offset (robot frame, m) into grey levels, with
// uniform noise in [-noise_level, noise_level] (clamped to [0, 1]) when noise_level > 0.
template <std::size_t N, typename Readings>
void SampleGrey(const sim::Entity& robot, const sim::FloorPart& floor, const Readings& readings, double noise_level,
                RandomStream& random, std::array<double, N>& grey) {
  const sim::BodyPart& b = robot.body;
  for (std::size_t i = 0; i < N; ++i) {
    const math::Vector2& o = readings[i].offset_m;
    const math::Vector2 p(b.position.x() + b.cos_yaw * o.x() - b.sin_yaw * o.y(),
                          b.position.y() + b.sin_yaw * o.x() + b.cos_yaw * o.y());
    double g = GreyLevel(floor.ColorAt(p));
    if (noise_level > 0) g = std::clamp(g + random.Uniform(-noise_level, noise_level), 0.0, 1.0);
    grey[i] = g;
  }
}

}  // namespace swarmanoid::plugins
