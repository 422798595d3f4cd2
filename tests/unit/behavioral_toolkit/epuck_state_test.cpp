// CCI_EPuckState (the e-puck's device table made a state) with hand-made devices, and the
// e-puck's diffusion behavior (user/controllers/epuck_diffusion_bt) on it.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "common/robots/epuck/ci_epuck_state.h"
#include "unit/epuck_rig.h"
#include "user/controllers/epuck_diffusion_bt/epuck_diffusion_bt.h"

using namespace swarmanoid;
using Catch::Matchers::Equals;

TEST_CASE("e-puck state: snapshot, desires, apply, copies", "[epuck_state]") {
  testing::EPuckRig rig;
  rig.proximity.Set()[7].value = 0.5;
  rig.ground.Set()[1].value = 0.25;
  rig.omni_camera.Enable();
  rig.omni_camera.Set() = {{Color::Red(), math::Radians(0.1), 0.2}};
  rig.wheels_sensor.Set().velocity_left_cm_s = 3.0;
  CCI_EPuckState state = rig.MakeState();
  state.ReadState();
  CHECK(state.GetProximityReadings()[7].value == 0.5);
  CHECK(state.GetProximityReadings()[7].angle.Value() == CCI_EPuckProximitySensor::SensorAngle(7).Value());
  CHECK(state.GetGroundReadings()[1].value == 0.25);
  CHECK(state.GetOmnidirectionalCameraBlobs().size() == 1);
  CHECK(state.GetWheelsReading().velocity_left_cm_s == 3.0);
  CHECK(state.NumLEDs() == 9);

  state.SetWheelsVelocity(4, -4);
  state.SetAllLEDsColor(Color::Green());
  state.SetLEDColor(8, Color::Blue());
  state.SetRangeAndBearingByte(1, 5);
  state.EnableOmnidirectionalCamera(false);
  CCI_EPuckState copy = state;
  copy.SetWheelsVelocity(1, 1);
  CHECK(state.GetDesiredWheels()->left_cm_s == 4);
  state.ApplyState();
  CHECK(rig.wheels.LeftVelocity() == 4);
  CHECK(rig.leds.Colors()[0] == Color::Green());
  CHECK(rig.leds.Colors()[8] == Color::Blue());
  CHECK(rig.rab_actuator.GetData()[1] == 5);
  CHECK_FALSE(rig.omni_camera.IsEnabled());
  // Wheels nobody drives stop.
  state.ReadState();
  CHECK_FALSE(state.AnyDesire());
  state.ApplyState();
  CHECK(rig.wheels.LeftVelocity() == 0);
  CHECK(rig.leds.Colors()[8] == Color::Blue());
}

TEST_CASE("e-puck state: an absent device is an error naming it", "[epuck_state]") {
  testing::EPuckRig rig({"epuck_ground"});
  CCI_EPuckState state = rig.MakeState();
  state.ReadState();
  CHECK_THROWS_WITH(state.GetGroundReadings(),
                    Equals("the e-puck state has no 'epuck_ground': add it to the controller's <sensors>"));
}

TEST_CASE("e-puck diffusion: straight ahead, turning away from what the IR sensors see", "[epuck_state]") {
  testing::EPuckRig rig;
  user::EPuckDiffusion diffusion;
  diffusion.Init(ConfigNode());
  CCI_EPuckState state = rig.MakeState();
  auto step = [&] {
    state.ReadState();
    diffusion.Step(state);
    state.ApplyState();
  };
  step();
  CHECK(diffusion.GetStateID() == user::EPuckDiffusion::kDiffuse);
  CHECK(rig.wheels.LeftVelocity() == 5);
  CHECK(rig.wheels.RightVelocity() == 5);
  CHECK(rig.leds.Colors()[0] == Color::Green());
  // Something front-left (IR7, 15 degrees CCW): the robot avoids, turning right.
  rig.proximity.Set()[7].value = 0.6;
  step();
  CHECK(diffusion.GetStateID() == user::EPuckDiffusion::kAvoid);
  CHECK(rig.wheels.LeftVelocity() == 5);
  CHECK(rig.wheels.RightVelocity() == -5);
  CHECK(rig.leds.Colors()[3] == Color::Red());
  // It keeps turning the same way while the obstacle drifts to the other side of the front.
  rig.proximity.Set()[7].value = 0.0;
  rig.proximity.Set()[0].value = 0.6;
  step();
  CHECK(rig.wheels.LeftVelocity() == 5);
  // Clear ahead (something behind does not count): diffusing again, the change recorded.
  rig.proximity.Set()[0].value = 0.0;
  rig.proximity.Set()[4].value = 0.9;
  step();
  CHECK(diffusion.GetStateID() == user::EPuckDiffusion::kDiffuse);
  CHECK(rig.wheels.RightVelocity() == 5);
  const auto& changes = rig.controller.StateChanges();
  REQUIRE(changes.size() == 2);
  CHECK(changes[0].to == "avoid");
  CHECK(changes[1].to == "diffuse");
}
