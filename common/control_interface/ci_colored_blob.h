#pragma once
#include "common/math/angles.h"
#include "common/utility/color.h"

namespace swarmanoid {

// A coloured light seen by a camera, reduced to where it is on the ground plane of the robot:
// the angle from the robot's front (counter-clockwise) and the distance to it.
struct ColoredBlob {
  Color color;
  math::Radians angle;     // from the robot's front, counter-clockwise, (-pi, pi]
  double distance_m = 0;   // metres, from the robot's centre (ground-projected)
};

}  // namespace swarmanoid
