#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "common/configuration/config_node.h"
#include "unit/footbot_rig.h"
#include "user/behaviors/random_walk.h"

using namespace swarmanoid;
using behaviors::RandomWalk;
using Catch::Matchers::Equals;

namespace {
ConfigDocument Params(const std::string& attributes) {
  return ConfigDocument::Parse("<controller>\n<params " + attributes + "/>\n</controller>", "rw.argos");
}
}  // namespace

TEST_CASE("random walk: rotate t_r ticks in direction d, straight t_t ticks at v, repeat",
          "[random_walk]") {
  testing::FootBotRig rig;  // the controller's stream: seed 42, "fb0/controller"
  CCI_FootBotState state = rig.MakeState();
  auto doc = Params(
      "random_walk_min_speed=\"4\" random_walk_max_speed=\"12\" random_walk_min_rotation_ticks=\"2\" "
      "random_walk_max_rotation_ticks=\"4\" random_walk_min_straight_ticks=\"3\" "
      "random_walk_max_straight_ticks=\"6\" random_walk_rotation_speed=\"7\"");
  RandomWalk walk;
  walk.Init(doc.Root().RequiredChild("params"));

  // The draws, in their documented order, from a twin of the robot's stream.
  RandomStream twin(42, "fb0/controller");
  for (int cycle = 0; cycle < 5; ++cycle) {
    const double v = twin.Uniform(4, 12);
    const auto t_r = twin.UniformInt(2, 4);
    const auto t_t = twin.UniformInt(3, 6);
    const int d = twin.Bernoulli(0.5) ? 1 : -1;
    for (std::int64_t i = 0; i < t_r; ++i) {
      state.ReadState();
      walk.Step(state);
      CHECK(walk.CurrentPhase() == (i + 1 < t_r ? RandomWalk::Phase::kRotating : RandomWalk::Phase::kStraight));
      REQUIRE(state.GetDesiredWheels());
      CHECK(state.GetDesiredWheels()->left_cm_s == -7.0 * d);
      CHECK(state.GetDesiredWheels()->right_cm_s == 7.0 * d);
    }
    CHECK(walk.LastDraw().speed_cm_s == v);
    CHECK(walk.LastDraw().rotation_ticks == static_cast<std::uint64_t>(t_r));
    CHECK(walk.LastDraw().straight_ticks == static_cast<std::uint64_t>(t_t));
    CHECK(walk.LastDraw().direction == d);
    for (std::int64_t i = 0; i < t_t; ++i) {
      state.ReadState();
      walk.Step(state);
      CHECK(state.GetDesiredWheels()->left_cm_s == v);
      CHECK(state.GetDesiredWheels()->right_cm_s == v);
    }
  }
}

TEST_CASE("random walk: draws stay within their intervals", "[random_walk]") {
  testing::FootBotRig rig(/*without=*/{}, /*seed=*/7);
  CCI_FootBotState state = rig.MakeState();
  RandomWalk walk;
  walk.SetParams({.min_speed_cm_s = 2, .max_speed_cm_s = 3, .min_rotation_ticks = 0,
                  .max_rotation_ticks = 1, .min_straight_ticks = 1, .max_straight_ticks = 2,
                  .rotation_speed_cm_s = 1});
  bool saw_no_rotation = false;
  for (int t = 0; t < 500; ++t) {
    state.ReadState();
    walk.Step(state);
    const auto& draw = walk.LastDraw();
    CHECK(draw.speed_cm_s >= 2);
    CHECK(draw.speed_cm_s < 3);
    CHECK(draw.rotation_ticks <= 1);
    CHECK((draw.straight_ticks == 1 || draw.straight_ticks == 2));
    saw_no_rotation = saw_no_rotation || draw.rotation_ticks == 0;
  }
  CHECK(saw_no_rotation);  // t_r = 0 goes straight at once
}

TEST_CASE("random walk: parameter errors name the attribute and line", "[random_walk]") {
  RandomWalk walk;
  auto inverted = Params("random_walk_min_speed=\"9\" random_walk_max_speed=\"3\"");
  CHECK_THROWS_WITH(walk.Init(inverted.Root().RequiredChild("params")),
                    Equals("rw.argos:2: <params> attribute 'random_walk_min_speed': min_speed > max_speed"));
  auto zero = Params("random_walk_min_straight_ticks=\"0\"");
  CHECK_THROWS_WITH(walk.Init(zero.Root().RequiredChild("params")),
                    Equals("rw.argos:2: <params> attribute 'random_walk_min_straight_ticks': expected a "
                           "value in [1, 4294967295], found 0"));
  // Parameter names carry the prefix.
  CHECK(walk.Parameters().size() == 7);
  CHECK(walk.Parameters()[0].name == "random_walk_min_speed");
  CHECK(walk.Parameters()[0].unit == "cm/s");
  CHECK(walk.Parameters()[0].default_value == "5");
  CHECK(RandomWalk("explore").Parameters()[0].name == "explore_min_speed");
}
