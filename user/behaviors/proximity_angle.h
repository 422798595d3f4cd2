#pragma once
#include <cstddef>

#include "common/math/angles.h"

namespace swarmanoid::behaviors {

// The angle of sensor `index` of a ring of `count` sensors numbered counter-clockwise from the
// front, sensor 0 half a step left of the front: (index + 0.5) · 360° / count, in (−180°, 180°].
// InputError when index >= count.
math::Radians GetProximityAngle(std::size_t index, std::size_t count);

}  // namespace swarmanoid::behaviors
