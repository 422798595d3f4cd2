#include "user/behaviors/proximity_angle.h"

#include <string>

#include "common/utility/errors.h"

namespace swarmanoid::behaviors {

math::Radians GetProximityAngle(std::size_t index, std::size_t count) {
  if (index >= count)
    throw InputError("proximity sensor " + std::to_string(index) + " does not exist in a ring of " +
                     std::to_string(count));
  return math::Radians((static_cast<double>(index) + 0.5) * math::kTwoPi / static_cast<double>(count))
      .SignedNormalized();
}

}  // namespace swarmanoid::behaviors
