// CCI_HandBotState and CCI_EyeBotState with hand-made devices (the rigs of their device tables).
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "common/robots/eyebot/ci_eyebot_state.h"
#include "common/robots/handbot/ci_handbot_state.h"
#include "unit/eyebot_rig.h"
#include "unit/handbot_rig.h"

using namespace swarmanoid;
using Catch::Matchers::Equals;

TEST_CASE("hand-bot state: snapshot, desires, apply", "[handbot_state]") {
  testing::HandBotRig rig;
  rig.leds.Resize(8);
  rig.proximity.Right()[3].value = 0.6;
  rig.head_camera.Set() = {{Color::Green(), math::Radians(0.2), 0.5}};
  CCI_HandBotState state = rig.MakeState();
  state.ReadState();
  CHECK(state.GetGripperProximity(CCI_HandBotState::Side::kRight)[3].value == 0.6);
  CHECK(state.GetGripperProximity(CCI_HandBotState::Side::kLeft)[3].value == 0.0);
  CHECK(state.GetHeadCameraBlobs().empty());  // the camera starts off
  state.EnableHeadCamera(true);
  state.SetArms({math::Radians(0.5), math::Radians(0.1), math::Radians(0.2)});
  state.SetGripper(CCI_HandBotState::Side::kLeft, {math::Radians(1.0), math::Radians(0.0)});
  state.WindRope(0.05);
  state.SetLEDColor(7, Color::Red());
  state.ApplyState();
  CHECK(rig.head_camera.IsEnabled());
  CHECK(rig.arms.GetHeadRotation().Value() == 0.5);
  CHECK(rig.arms.GetRightAperture().Value() == 0.2);
  CHECK(rig.grippers.GetGripper(CCI_HandBotGrippersActuator::Side::kLeft).rotation.Value() == 1.0);
  CHECK(rig.grippers.GetGripper(CCI_HandBotGrippersActuator::Side::kRight).aperture.Value() == math::kPi / 2);
  CHECK(rig.rope.GetCommand() == CCI_HandBotRopeLauncherActuator::Command::kWind);
  CHECK(rig.rope.GetSpeed() == 0.05);
  CHECK(rig.leds.Colors()[7] == Color::Red());

  // Nothing set: everything holds.
  state.ReadState();
  CHECK(state.GetHeadCameraBlobs().size() == 1);
  CHECK_FALSE(state.GetDesiredArms());
  CHECK_FALSE(state.AnyDesire());
  state.ApplyState();
  CHECK(rig.arms.GetHeadRotation().Value() == 0.5);
  CHECK(rig.rope.GetCommand() == CCI_HandBotRopeLauncherActuator::Command::kWind);

  // Copies do not leak.
  CCI_HandBotState copy = state;
  copy.LaunchRope();
  CHECK_FALSE(state.GetDesiredRope());
  state.OverrideDesires(copy);
  CHECK(state.GetDesiredRope()->command == CCI_HandBotRopeLauncherActuator::Command::kLaunch);
}

TEST_CASE("hand-bot state: range and bearing, positioning and battery", "[handbot_state]") {
  testing::HandBotRig rig;
  CCI_RangeAndBearingSensor::Packet packet;
  packet.range_m = 1.5;
  packet.data[3] = 42;
  rig.rab_sensor.Set() = {packet, packet};
  rig.positioning.Set().position_m = math::Vector3(1, 2, 0.5);
  rig.battery.Set().available_charge = 0.25;
  CCI_HandBotState state = rig.MakeState();
  state.ReadState();
  REQUIRE(state.GetRangeAndBearingPackets().size() == 2);
  CHECK(state.GetRangeAndBearingPackets()[1].range_m == 1.5);
  CHECK(state.GetRangeAndBearingPackets()[1].data[3] == 42);
  CHECK(state.GetPositioning().position_m == math::Vector3(1, 2, 0.5));
  CHECK(state.GetBatteryReading().available_charge == 0.25);

  state.SetRangeAndBearingByte(2, 7);
  CHECK(*state.GetDesiredRangeAndBearingByte(2) == 7);
  CHECK_FALSE(state.GetDesiredRangeAndBearingByte(3));
  // A parallel copy's bytes come back, byte by byte; the later write wins.
  CCI_HandBotState copy = state;
  copy.SetRangeAndBearingByte(4, 9);
  state.OverrideDesires(copy);
  state.ApplyState();
  CHECK(rig.rab_actuator.GetData()[2] == 7);
  CHECK(rig.rab_actuator.GetData()[4] == 9);
  CHECK(rig.rab_actuator.GetData()[0] == 0);

  // Without the devices, each access names the one missing.
  testing::HandBotRig bare({"range_and_bearing"});
  CCI_HandBotState without = bare.MakeState();
  without.ReadState();
  CHECK_THROWS_WITH(without.GetRangeAndBearingPackets(),
                    Equals("the hand-bot state has no 'range_and_bearing': add it to the controller's <sensors>"));
  CHECK_THROWS_WITH(without.SetRangeAndBearingByte(0, 1),
                    Equals("the hand-bot state has no 'range_and_bearing': add it to the controller's <actuators>"));
}

TEST_CASE("hand-bot state: an absent device is an error naming it", "[handbot_state]") {
  testing::TestController controller;
  CCI_HandBotState state(controller);
  state.ReadState();
  CHECK_THROWS_WITH(state.LaunchRope(), Equals("the hand-bot state has no 'handbot_rope_launcher': "
                                               "add it to the controller's <actuators>"));
  CHECK_THROWS_WITH(state.GetHeadCameraBlobs(), Equals("the hand-bot state has no 'handbot_head_camera': "
                                                       "add it to the controller's <sensors>"));
}

TEST_CASE("eye-bot state: snapshot, desires, apply", "[eyebot_state]") {
  testing::EyeBotRig rig;
  rig.attitude.Set().yaw = math::Radians(0.4);
  rig.altitude.Set(2.5);
  rig.attached.Set(true);
  rig.camera_sensor.Enable();
  rig.camera_sensor.Set() = {{Color::Red(), math::Radians(1), 0.9}};
  rig.camera_sensor.SetPan(math::Radians(0.3));
  rig.scanner.Set() = {{math::Radians(0), 3.0}};
  rig.rab_sensor.Set().resize(2);
  CCI_EyeBotState state = rig.MakeState();
  state.ReadState();
  CHECK(state.GetAttitude().yaw.Value() == 0.4);
  CHECK(state.GetAltitude() == 2.5);
  CHECK(state.IsAttachedToCeiling());
  CHECK(state.GetCameraBlobs().size() == 1);
  CHECK(state.GetCameraPanTilt().pan.Value() == 0.3);
  CHECK(state.GetDistanceScannerReadings()[0].distance_m == 3.0);
  CHECK(state.GetRangeAndBearingPackets().size() == 2);

  state.SetFlightTarget({math::Vector3(1, 2, 3), math::Radians(0.5)});
  state.AttachToCeiling(false);
  state.SetCameraPanTilt({math::Radians(0.1), math::Radians(0.2)});
  state.SetLightColor(Color::Blue());
  state.SetRangeAndBearingByte(0, 9);
  state.ApplyState();
  CHECK(rig.flight.GetTargetPosition() == math::Vector3(1, 2, 3));
  CHECK(rig.flight.GetTargetYaw().Value() == 0.5);
  CHECK_FALSE(rig.ceiling.WantsAttached());
  CHECK(rig.camera.GetTilt().Value() == 0.2);
  CHECK(rig.light.GetColor() == Color::Blue());
  CHECK(rig.rab_actuator.GetData()[0] == 9);

  // Unset: the eye-bot keeps its target (hovers).
  state.ReadState();
  state.ApplyState();
  CHECK(rig.flight.GetTargetPosition() == math::Vector3(1, 2, 3));

  testing::TestController bare;
  CCI_EyeBotState empty(bare);
  CHECK_THROWS_WITH(empty.GetAltitude(), Equals("the eye-bot state has no 'eyebot_altitude': add it "
                                                "to the controller's <sensors>"));
}
