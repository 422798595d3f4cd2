#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include "unit/footbot_rig.h"
#include "user/behaviors/wheels_from_vector.h"

using namespace swarmanoid;
using namespace swarmanoid::behaviors;
using Catch::Matchers::WithinAbs;

namespace {
CCI_FootBotState::WheelVelocities W(math::Vector2 v, WheelsMode mode, double max = 10) {
  return WheelsSpeedFromVector(v, max, mode);
}
}  // namespace

TEST_CASE("wheels from vector, no reverse", "[wheels]") {
  auto w = W({8, 0}, WheelsMode::kNoReverse);
  CHECK(w.left_cm_s == 8);
  CHECK(w.right_cm_s == 8);
  w = W({30, 0}, WheelsMode::kNoReverse);  // capped at the top speed
  CHECK(w.left_cm_s == 10);
  w = W({0, 10}, WheelsMode::kNoReverse);  // 90 degrees left: turn in place
  CHECK(w.left_cm_s == -10);
  CHECK(w.right_cm_s == 10);
  w = W(math::FromPolar(10, math::Radians(math::Degrees(45))), WheelsMode::kNoReverse);  // pivot
  CHECK_THAT(w.left_cm_s, WithinAbs(0, 1e-9));
  CHECK_THAT(w.right_cm_s, WithinAbs(10, 1e-9));
  w = W(math::FromPolar(9, math::Radians(math::Degrees(-30))), WheelsMode::kNoReverse);
  CHECK_THAT(w.left_cm_s, WithinAbs(9, 1e-9));
  CHECK_THAT(w.right_cm_s, WithinAbs(3, 1e-9));  // 9 (1 - 2/3)
  w = W({-10, 0}, WheelsMode::kNoReverse);  // behind: turn in place, never backwards
  CHECK(w.left_cm_s == -10);
  CHECK(w.right_cm_s == 10);
  w = W({0, 0}, WheelsMode::kNoReverse);
  CHECK(w.left_cm_s == 0);
  CHECK(w.right_cm_s == 0);
}

TEST_CASE("wheels from vector, with reverse", "[wheels]") {
  auto w = W({8, 0}, WheelsMode::kWithReverse);  // in front: as without reverse
  CHECK(w.left_cm_s == 8);
  CHECK(w.right_cm_s == 8);
  w = W({-8, 0}, WheelsMode::kWithReverse);  // straight behind: straight backwards
  CHECK(w.left_cm_s == -8);
  CHECK(w.right_cm_s == -8);
  // Behind-left at 135 degrees: backwards, turning clockwise so the rear swings to it.
  w = W(math::FromPolar(10, math::Radians(math::Degrees(135))), WheelsMode::kWithReverse);
  CHECK_THAT(w.left_cm_s, WithinAbs(0, 1e-9));
  CHECK_THAT(w.right_cm_s, WithinAbs(-10, 1e-9));
}

TEST_CASE("wheels from vector, reverse only", "[wheels]") {
  auto w = W({-8, 0}, WheelsMode::kReverseOnly);
  CHECK(w.left_cm_s == -8);
  CHECK(w.right_cm_s == -8);
  w = W({8, 0}, WheelsMode::kReverseOnly);  // in front: turn in place to bring the rear round
  CHECK(w.left_cm_s == -8);
  CHECK(w.right_cm_s == 8);
  w = W(math::FromPolar(10, math::Radians(math::Degrees(-150))), WheelsMode::kReverseOnly);
  // Mirrored: the rear's frame sees the target at +30 degrees, i.e. forward (10/3, 10), negated
  // and swapped.
  CHECK_THAT(w.left_cm_s, WithinAbs(-10, 1e-9));
  CHECK_THAT(w.right_cm_s, WithinAbs(-10.0 / 3, 1e-9));
}

TEST_CASE("SetWheelsSpeedFromVector writes the state's wheel desire", "[wheels]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  SetWheelsSpeedFromVector(state, {0, 5}, 10);
  CHECK(state.GetDesiredWheels()->left_cm_s == -5);
  SetWheelsSpeedFromVectorWithReverse(state, {-5, 0}, 10);
  CHECK(state.GetDesiredWheels()->right_cm_s == -5);
  SetWheelsSpeedFromVectorReverseOnly(state, {-4, 0}, 3);
  CHECK(state.GetDesiredWheels()->left_cm_s == -3);
}
