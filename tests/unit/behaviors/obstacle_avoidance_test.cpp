#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>

#include "common/configuration/config_node.h"
#include "unit/footbot_rig.h"
#include "user/behaviors/obstacle_avoidance.h"

using namespace swarmanoid;
using behaviors::ObstacleAvoidance;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;

namespace {
double Deg(math::Radians r) { return math::Degrees(r).Value(); }
}  // namespace

TEST_CASE("obstacle avoidance, dummy: turn away from the strongest reading", "[obstacle_avoidance]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  ObstacleAvoidance avoid;
  avoid.SetParams({.method = ObstacleAvoidance::Method::kDummy, .threshold = 0.1, .speed_cm_s = 10});

  rig.SetOnlyProximity(2, 0.5);  // 37.5 degrees, on the left
  rig.proximity.Set()[20].value = 0.3;  // weaker, on the right
  state.ReadState();
  avoid.Step(state);
  CHECK(avoid.ObstacleSeen());
  CHECK_THAT(Deg(avoid.ObstacleAngle()), WithinAbs(37.5, 1e-12));
  CHECK(state.GetDesiredWheels()->left_cm_s == 10);  // turn right
  CHECK(state.GetDesiredWheels()->right_cm_s == -10);

  rig.SetOnlyProximity(20, 0.5);  // -52.5 degrees, on the right
  state.ReadState();
  avoid.Step(state);
  CHECK_THAT(Deg(avoid.ObstacleAngle()), WithinAbs(-52.5, 1e-12));
  CHECK(state.GetDesiredWheels()->left_cm_s == -10);  // turn left
  CHECK(state.GetDesiredWheels()->right_cm_s == 10);

  rig.SetOnlyProximity(7, 0.1);  // not above the threshold
  state.ReadState();
  avoid.Step(state);
  CHECK_FALSE(avoid.ObstacleSeen());
  CHECK_FALSE(state.GetDesiredWheels());  // writes nothing
}

TEST_CASE("obstacle avoidance, vector: steer along the opposite of the summed readings",
          "[obstacle_avoidance]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  ObstacleAvoidance avoid;
  avoid.SetParams({.method = ObstacleAvoidance::Method::kVector, .threshold = 0.1, .speed_cm_s = 10,
                   .alpha = 1.0, .window = 1});

  // Two equal readings at +/-7.5 degrees: the obstacle is dead ahead; its opposite is straight
  // behind, so turn in place.
  rig.SetOnlyProximity(0, 0.5);
  rig.proximity.Set()[23].value = 0.5;
  state.ReadState();
  avoid.Step(state);
  CHECK(avoid.ObstacleSeen());
  CHECK_THAT(Deg(avoid.ObstacleAngle()), WithinAbs(0, 1e-9));
  CHECK_THAT(std::abs(state.GetDesiredWheels()->left_cm_s), WithinAbs(10, 1e-9));
  CHECK(state.GetDesiredWheels()->right_cm_s == -state.GetDesiredWheels()->left_cm_s);

  // Obstacle behind (sensor 12, -172.5 degrees): go forward, slightly left (+7.5 degrees):
  // left = 10 (1 - 2 * 7.5 / 90), right = 10.
  rig.SetOnlyProximity(12, 0.8);
  state.ReadState();
  avoid.Step(state);
  CHECK_THAT(Deg(avoid.ObstacleAngle()), WithinAbs(-172.5, 1e-9));
  CHECK_THAT(state.GetDesiredWheels()->left_cm_s, WithinAbs(10 * (1 - 15.0 / 90), 1e-9));
  CHECK_THAT(state.GetDesiredWheels()->right_cm_s, WithinAbs(10, 1e-9));

  // Nothing seen: nothing written.
  rig.SetOnlyProximity(0, 0.0);
  state.ReadState();
  avoid.Step(state);
  CHECK_FALSE(avoid.ObstacleSeen());
  CHECK_FALSE(state.GetDesiredWheels());
}

TEST_CASE("obstacle avoidance, vector: the filter remembers", "[obstacle_avoidance]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  ObstacleAvoidance avoid;
  avoid.SetParams({.method = ObstacleAvoidance::Method::kVector, .threshold = 0.2, .speed_cm_s = 10,
                   .alpha = 0.5, .window = 1});
  rig.SetOnlyProximity(6, 0.5);  // |sum| = 0.5: filtered 0.25 now, 0.25 next tick, 0 after
  state.ReadState();
  avoid.Step(state);
  CHECK(avoid.ObstacleSeen());
  rig.SetOnlyProximity(6, 0.0);
  state.ReadState();
  avoid.Step(state);
  CHECK(avoid.ObstacleSeen());
  CHECK_THAT(Deg(avoid.ObstacleAngle()), WithinAbs(97.5, 1e-9));
  state.ReadState();
  avoid.Step(state);
  CHECK_FALSE(avoid.ObstacleSeen());
  // The window can change at run time.
  avoid.Filter().SetWindow(4);
  CHECK(avoid.Filter().Window() == 4);
}

TEST_CASE("obstacle avoidance: parameters from the XML", "[obstacle_avoidance]") {
  auto doc = ConfigDocument::Parse(
      "<params obstacle_avoidance_method=\"dummy\" obstacle_avoidance_threshold=\"0.3\" "
      "obstacle_avoidance_speed=\"4\"/>", "oa.argos");
  ObstacleAvoidance avoid;
  avoid.Init(doc.Root());
  CHECK(avoid.GetParams().method == ObstacleAvoidance::Method::kDummy);
  CHECK(avoid.GetParams().threshold == 0.3);
  CHECK(avoid.GetParams().speed_cm_s == 4);
  CHECK(avoid.GetParams().window == 5);  // the default

  auto bad = ConfigDocument::Parse("<params\n obstacle_avoidance_method=\"vectorial\"/>", "oa.argos");
  CHECK_THROWS_WITH(avoid.Init(bad.Root()),
                    Equals("oa.argos:1: <params> attribute 'obstacle_avoidance_method': expected dummy "
                           "or vector, found \"vectorial\""));
}
