#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include "common/configuration/config_node.h"
#include "unit/footbot_rig.h"
#include "user/behaviors/go_to_light.h"

using namespace swarmanoid;
using behaviors::GoToLight;
using Catch::Matchers::WithinAbs;

TEST_CASE("go to light: steer towards the strongest reading", "[go_to_light]") {
  testing::FootBotRig rig;
  for (auto& r : rig.light.Set()) r.value = 0.2;
  rig.light.Set()[1].value = 0.9;  // 22.5 degrees: left = 10 (1 - 2 * 22.5 / 90) = 5
  CCI_FootBotState state = rig.MakeState();
  GoToLight go;
  auto doc = ConfigDocument::Parse("<params go_to_light_threshold=\"0.5\" go_to_light_speed=\"10\"/>", "t");
  go.Init(doc.Root());
  state.ReadState();
  go.Step(state);
  CHECK(go.LightSeen());
  CHECK_THAT(math::Degrees(go.LightAngle()).Value(), WithinAbs(22.5, 1e-12));
  CHECK_THAT(state.GetDesiredWheels()->left_cm_s, WithinAbs(5, 1e-9));
  CHECK_THAT(state.GetDesiredWheels()->right_cm_s, WithinAbs(10, 1e-9));

  rig.light.Set()[1].value = 0.2;
  rig.light.Set()[16].value = 0.6;  // 247.5 = -112.5 degrees: behind-right, turn in place right
  state.ReadState();
  go.Step(state);
  CHECK_THAT(state.GetDesiredWheels()->left_cm_s, WithinAbs(10, 1e-9));
  CHECK_THAT(state.GetDesiredWheels()->right_cm_s, WithinAbs(-10, 1e-9));

  rig.light.Set()[16].value = 0.5;  // not above the threshold
  state.ReadState();
  go.Step(state);
  CHECK_FALSE(go.LightSeen());
  CHECK_FALSE(state.GetDesiredWheels());
}
