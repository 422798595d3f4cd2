#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/utility/errors.h"
#include "user/behaviors/proximity_angle.h"

using namespace swarmanoid;
using behaviors::GetProximityAngle;
using Catch::Matchers::WithinAbs;

TEST_CASE("GetProximityAngle: (i + 0.5) * 360 / n, signed", "[proximity_angle]") {
  auto deg = [](math::Radians r) { return math::Degrees(r).Value(); };
  CHECK_THAT(deg(GetProximityAngle(0, 24)), WithinAbs(7.5, 1e-12));
  CHECK_THAT(deg(GetProximityAngle(11, 24)), WithinAbs(172.5, 1e-12));
  CHECK_THAT(deg(GetProximityAngle(12, 24)), WithinAbs(-172.5, 1e-12));
  CHECK_THAT(deg(GetProximityAngle(23, 24)), WithinAbs(-7.5, 1e-12));
  CHECK_THAT(deg(GetProximityAngle(1, 4)), WithinAbs(135, 1e-12));
  // The same layout as the foot-bot's ring.
  for (std::size_t i = 0; i < 24; ++i)
    CHECK(GetProximityAngle(i, 24).Value() == CCI_FootBotProximitySensor().GetReadings()[i].angle.Value());
  CHECK_THROWS_AS(GetProximityAngle(24, 24), InputError);
  CHECK_THROWS_AS(GetProximityAngle(0, 0), InputError);
}
