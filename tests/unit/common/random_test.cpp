#include <catch2/catch_test_macros.hpp>

#include "common/utility/random.h"

using swarmanoid::RandomStream;

TEST_CASE("random streams: same seed and name, same numbers; Reset replays", "[random]") {
  RandomStream a(7, "fb1/controller"), b(7, "fb1/controller"), c(7, "fb2/controller");
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.Next();
    CHECK(x == b.Next());
    differs = differs || x != c.Next();
  }
  CHECK(differs);
  RandomStream d(7, "fb1/controller");
  const double first = d.Uniform01();
  d.Gaussian(0, 1);
  d.Reset();
  CHECK(d.Uniform01() == first);
}

TEST_CASE("random streams: distributions stay in range", "[random]") {
  RandomStream r(1, "range");
  bool lo = false, hi = false;
  for (int i = 0; i < 10000; ++i) {
    const double u = r.Uniform(2.0, 3.0);
    CHECK(u >= 2.0);
    CHECK(u < 3.0);
    const auto k = r.UniformInt(-1, 1);
    CHECK(k >= -1);
    CHECK(k <= 1);
    lo = lo || k == -1;
    hi = hi || k == 1;
  }
  CHECK(lo);
  CHECK(hi);  // both ends included
  CHECK_FALSE(r.Bernoulli(0.0));
  CHECK(r.Bernoulli(1.0));
}
