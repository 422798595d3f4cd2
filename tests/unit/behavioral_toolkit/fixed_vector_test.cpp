#include <catch2/catch_test_macros.hpp>

#include <vector>

#include "common/behavioral_toolkit/fixed_vector.h"

using namespace swarmanoid;

TEST_CASE("fixed vector: push, assign with truncation, iterate", "[fixed_vector]") {
  FixedVector<int, 3> v;
  CHECK(v.empty());
  CHECK(v.push_back(1));
  CHECK(v.push_back(2));
  CHECK(v.push_back(3));
  CHECK(v.full());
  CHECK_FALSE(v.push_back(4));
  CHECK(v.size() == 3);
  CHECK(v.assign(std::vector<int>{7, 8, 9, 10, 11}) == 2);
  std::vector<int> seen(v.begin(), v.end());
  CHECK(seen == std::vector<int>{7, 8, 9});
  CHECK(v.assign(std::vector<int>{5}) == 0);
  CHECK(v.size() == 1);
  CHECK(v[0] == 5);
  v.clear();
  CHECK(v.begin() == v.end());
}
