#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "common/utility/errors.h"
#include "user/behaviors/filter_vector.h"

using namespace swarmanoid;
using behaviors::FilterVector;
using Catch::Matchers::ContainsSubstring;

TEST_CASE("FilterVector: V = a V_t + (1 - a) / W sum of the W previous inputs", "[filter_vector]") {
  FilterVector f(0.5, 2);
  // The history starts at zero.
  CHECK(f.Filter({1, 2}) == math::Vector2(0.5, 1.0));
  CHECK(f.Filter({3, 0}) == math::Vector2(1.75, 0.5));   // 1.5 + 0.25 * (1, 2)
  CHECK(f.Filter({5, 0}) == math::Vector2(3.5, 0.5));    // 2.5 + 0.25 * ((1, 2) + (3, 0))
  CHECK(f.Filter({7, 0}) == math::Vector2(5.5, 0.0));    // 3.5 + 0.25 * (3 + 5): (1, 2) is gone
}

TEST_CASE("FilterVector: alpha and window change at run time", "[filter_vector]") {
  FilterVector f(0.5, 2);
  f.Filter({5, 0});
  f.Filter({7, 0});
  // A wider window keeps the inputs it had (5, 7) and pads with zero.
  f.SetWindow(3);
  f.SetAlpha(0.25);
  CHECK(f.Window() == 3);
  CHECK(f.Alpha() == 0.25);
  CHECK(f.Filter({2, 0}) == math::Vector2(3.5, 0));  // 0.5 + 0.75 / 3 * (0 + 5 + 7)
  CHECK(f.Filter({4, 0}) == math::Vector2(4.5, 0));  // 1 + 0.25 * (5 + 7 + 2)
  // A narrower window keeps the newest.
  f.SetWindow(1);
  CHECK(f.Filter({0, 0}) == math::Vector2(3, 0));    // 0.75 * 4
  f.SetAlpha(1.0);
  CHECK(f.Filter({-1, 8}) == math::Vector2(-1, 8));  // alpha 1: no filtering
  f.Reset();
  f.SetAlpha(0.0);
  CHECK(f.Filter({9, 9}) == math::Vector2(0, 0));    // alpha 0: only the (forgotten) past
}

TEST_CASE("FilterVector: bad alpha or window", "[filter_vector]") {
  CHECK_THROWS_WITH(FilterVector(1.5, 1), ContainsSubstring("alpha must be in [0, 1]"));
  FilterVector f;
  CHECK_THROWS_WITH(f.SetWindow(0), ContainsSubstring("at least 1"));
  CHECK_THROWS_AS(f.SetAlpha(-0.1), InputError);
}
