#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include "common/math/angles.h"
#include "common/math/vectors.h"

using namespace swarmanoid::math;
using Catch::Matchers::WithinAbs;

TEST_CASE("angles: signed normalisation, -pi excluded, pi included", "[angles]") {
  CHECK(Radians(kPi).SignedNormalized().Value() == kPi);
  CHECK(Radians(-kPi).SignedNormalized().Value() == kPi);  // -pi is excluded
  CHECK_THAT(Radians(3 * kPi / 2).SignedNormalized().Value(), WithinAbs(-kPi / 2, 1e-15));
  CHECK_THAT(Radians(-5 * kPi / 2).SignedNormalized().Value(), WithinAbs(-kPi / 2, 1e-15));
  CHECK(Radians(0.25).SignedNormalized().Value() == 0.25);
}

TEST_CASE("angles: unsigned normalisation, 0 included, 2pi excluded", "[angles]") {
  CHECK_THAT(Radians(-kPi / 2).UnsignedNormalized().Value(), WithinAbs(3 * kPi / 2, 1e-15));
  CHECK(Radians(kTwoPi).UnsignedNormalized().Value() == 0.0);
  CHECK(Radians(1.0).UnsignedNormalized().Value() == 1.0);
}

TEST_CASE("angles: degrees, differences, vectors", "[angles]") {
  CHECK_THAT(Radians(Degrees(90)).Value(), WithinAbs(kPi / 2, 1e-15));
  CHECK_THAT(Degrees(Radians(kPi)).Value(), WithinAbs(180, 1e-12));
  CHECK_THAT(AngleDifference(Radians(Degrees(170)), Radians(Degrees(-170))).Value(),
             WithinAbs(Radians(Degrees(-20)).Value(), 1e-12));
  CHECK_THAT(Angle(Vector2(0, 2)).Value(), WithinAbs(kPi / 2, 1e-15));
  const Vector2 v = Rotate(Vector2(1, 0), Radians(kPi / 2));
  CHECK_THAT(v.x(), WithinAbs(0, 1e-15));
  CHECK_THAT(v.y(), WithinAbs(1, 1e-15));
}
