// CCI_FootBotState with hand-made devices: snapshot, desires, the apply rule, absent devices,
// copies and their cost.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

#include "common/robots/footbot/ci_footbot_state.h"
#include "unit/footbot_rig.h"

using namespace swarmanoid;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::Equals;

// Counts heap allocations while armed: the copy test asserts there are none. Not under clang's
// ThreadSanitizer, whose static runtime defines operator new and delete itself (the link fails
// with two definitions); the Release and ASan builds keep the check.
#if defined(__SANITIZE_THREAD__)
#define SWARMANOID_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SWARMANOID_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef SWARMANOID_COUNT_ALLOCATIONS
#define SWARMANOID_COUNT_ALLOCATIONS 1
#endif

#if SWARMANOID_COUNT_ALLOCATIONS
namespace {
thread_local bool g_count_allocations = false;
thread_local int g_allocations = 0;
}  // namespace
void* operator new(std::size_t size) {
  if (g_count_allocations) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

TEST_CASE("foot-bot state: ReadState snapshots every configured sensor", "[footbot_state]") {
  testing::FootBotRig rig;
  rig.proximity.Set()[5].value = 0.75;
  rig.motor_ground.Set()[2].value = 0.25;
  rig.base_ground.Set()[3].value = 1.0;
  rig.light.Set()[23].value = 0.5;
  rig.omni_camera.Enable();
  rig.omni_camera.Set() = {{Color::Red(), math::Radians(0.5), 0.3}, {Color::Blue(), math::Radians(-1), 0.7}};
  rig.ceiling_camera.Enable();
  rig.ceiling_camera.Set() = {{Color::Green(), math::Radians(2.0), 1.5}};
  CCI_RangeAndBearingSensor::Packet packet;
  packet.range_m = 0.8;
  packet.data[9] = 77;
  rig.rab_sensor.Set() = {packet};
  rig.scanner_sensor.SetShort() = {{math::Radians(0.1), 0.12}};
  rig.scanner_sensor.SetLong() = {{math::Radians(0.2), 1.2}, {math::Radians(0.3), -1.0}};
  rig.gripper_sensor.Set().gripping = true;
  rig.turret_encoder.Set(math::Radians(1.25));
  rig.wheels_sensor.Set().velocity_left_cm_s = 3.5;
  rig.battery.Set().available_charge = 0.4;
  rig.positioning.Set().position_m = math::Vector3(1, 2, 0);
  rig.controller.SetTick(17);

  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  CHECK(state.Tick() == 17);
  CHECK(state.RobotId() == "fb0");
  CHECK(state.GetProximityReadings()[5].value == 0.75);
  CHECK(state.GetProximityReadings()[4].value == 0.0);
  CHECK(state.GetProximityReadings()[0].angle.Value() == math::Radians(math::Degrees(7.5)).Value());
  CHECK(state.GetMotorGroundReadings()[2].value == 0.25);
  CHECK(state.GetBaseGroundReadings()[3].value == 1.0);
  CHECK(state.GetLightReadings()[23].value == 0.5);
  REQUIRE(state.GetOmnidirectionalCameraBlobs().size() == 2);
  CHECK(state.GetOmnidirectionalCameraBlobs()[1].color == Color::Blue());
  CHECK(state.GetOmnidirectionalCameraBlobs()[1].distance_m == 0.7);
  REQUIRE(state.GetCeilingCameraBlobs().size() == 1);
  CHECK(state.GetCeilingCameraBlobs()[0].angle.Value() == 2.0);
  REQUIRE(state.GetRangeAndBearingPackets().size() == 1);
  CHECK(state.GetRangeAndBearingPackets()[0].data[9] == 77);
  CHECK(state.GetRangeAndBearingPackets()[0].range_m == 0.8);
  CHECK(state.GetDistanceScannerShortRange().size() == 1);
  CHECK(state.GetDistanceScannerLongRange().size() == 2);
  CHECK(state.GetDistanceScannerLongRange()[1].distance_m == -1.0);
  CHECK(state.GetGripperReading().gripping);
  CHECK(state.GetTurretRotation().Value() == 1.25);
  CHECK(state.GetWheelsReading().velocity_left_cm_s == 3.5);
  CHECK(state.GetBatteryReading().available_charge == 0.4);
  CHECK(state.GetPositioningReading().position_m.y() == 2.0);
  CHECK(state.Dropped() == 0);

  // The snapshot does not follow the sensors until the next ReadState.
  rig.proximity.Set()[5].value = 0.1;
  CHECK(state.GetProximityReadings()[5].value == 0.75);
  state.ReadState();
  CHECK(state.GetProximityReadings()[5].value == 0.1);
}

TEST_CASE("foot-bot state: a disabled camera has no blobs; more than the capacity are dropped",
          "[footbot_state]") {
  testing::FootBotRig rig;
  rig.omni_camera.Set().assign(CCI_FootBotState::kMaxBlobs + 6, {Color::Red(), math::Radians(0), 1.0});
  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  CHECK(state.GetOmnidirectionalCameraBlobs().empty());  // cameras start disabled
  rig.omni_camera.Enable();
  state.ReadState();
  CHECK(state.GetOmnidirectionalCameraBlobs().size() == CCI_FootBotState::kMaxBlobs);
  CHECK(state.Dropped() == 6);
}

TEST_CASE("foot-bot state: ApplyState writes what was set; wheels stop, LEDs keep", "[footbot_state]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  rig.wheels.SetLinearVelocity(9, 9);
  rig.leds.SetAllColors(Color::Yellow());
  rig.beacon.SetColor(Color::Magenta());

  state.ReadState();
  state.SetWheelsVelocity(3.0, -4.0);
  state.SetLEDColor(2, Color::Red());
  state.ApplyState();
  CHECK(rig.wheels.LeftVelocity() == 3.0);
  CHECK(rig.wheels.RightVelocity() == -4.0);
  CHECK(rig.leds.Colors()[2] == Color::Red());
  CHECK(rig.leds.Colors()[3] == Color::Yellow());  // untouched LED keeps its colour
  CHECK(rig.beacon.GetColor() == Color::Magenta());

  // Next tick nobody writes: the wheels stop, the LEDs and the beacon keep.
  state.ReadState();
  CHECK_FALSE(state.AnyDesire());
  state.ApplyState();
  CHECK(rig.wheels.LeftVelocity() == 0.0);
  CHECK(rig.wheels.RightVelocity() == 0.0);
  CHECK(rig.leds.Colors()[2] == Color::Red());
  CHECK(rig.beacon.GetColor() == Color::Magenta());
}

TEST_CASE("foot-bot state: every actuator desire reaches its actuator", "[footbot_state]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  state.SetAllLEDsColor(Color::Cyan());
  state.SetBeaconColor(Color::Orange());
  state.LockGripper();
  state.SetTurretRotationSpeed(0.5);
  state.SetRangeAndBearingByte(3, 200);
  state.SetDistanceScannerRPM(60);
  state.EnableOmnidirectionalCamera(true);
  state.EnableCeilingCamera(true);
  rig.rab_actuator.SetData(0, 11);
  state.ApplyState();
  for (const Color& c : rig.leds.Colors()) CHECK(c == Color::Cyan());
  CHECK(rig.beacon.GetColor() == Color::Orange());
  CHECK(rig.gripper.IsLocked());
  CHECK(rig.turret.GetMode() == CCI_FootBotTurretActuator::Mode::kSpeedControl);
  CHECK(rig.turret.GetRotationSpeed() == 0.5);
  CHECK(rig.rab_actuator.GetData()[3] == 200);
  CHECK(rig.rab_actuator.GetData()[0] == 11);  // bytes not set keep their value
  CHECK(rig.scanner.GetMode() == CCI_FootBotDistanceScannerActuator::Mode::kSpeedControl);
  CHECK(rig.scanner.GetRPM() == 60);
  CHECK(rig.omni_camera.IsEnabled());
  CHECK(rig.ceiling_camera.IsEnabled());

  state.ReadState();
  state.SetGripperAperture(math::Radians(0.3));
  state.SetTurretRotation(math::Radians(-1.0));
  state.SetDistanceScannerAngle(math::Radians(0.7));
  state.EnableOmnidirectionalCamera(false);
  RangeAndBearingPayload payload{};
  payload[9] = 5;
  state.SetRangeAndBearingData(payload);
  state.ApplyState();
  CHECK_FALSE(rig.gripper.IsLocked());
  CHECK(rig.gripper.GetAperture().Value() == 0.3);
  CHECK(rig.turret.GetMode() == CCI_FootBotTurretActuator::Mode::kPositionControl);
  CHECK(rig.turret.GetRotation().Value() == -1.0);
  CHECK(rig.scanner.GetAngle().Value() == 0.7);
  CHECK_FALSE(rig.omni_camera.IsEnabled());
  CHECK(rig.rab_actuator.GetData()[0] == 0);
  CHECK(rig.rab_actuator.GetData()[9] == 5);

  state.ReadState();
  state.SetTurretPassive();
  state.DisableDistanceScanner();
  state.ApplyState();
  CHECK(rig.turret.GetMode() == CCI_FootBotTurretActuator::Mode::kOff);
  CHECK(rig.scanner.GetMode() == CCI_FootBotDistanceScannerActuator::Mode::kOff);
}

TEST_CASE("foot-bot state: an absent device is an error naming it", "[footbot_state]") {
  testing::FootBotRig rig({"colored_blob_omnidirectional_camera", "leds", "differential_steering"});
  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  CHECK_FALSE(state.Has(CCI_FootBotState::Device::kOmnidirectionalCamera));
  CHECK(state.Has(CCI_FootBotState::Device::kProximity));
  CHECK_THROWS_WITH(state.GetOmnidirectionalCameraBlobs(),
                    Equals("the foot-bot state has no 'colored_blob_omnidirectional_camera': add it "
                           "to the controller's <sensors>"));
  CHECK_THROWS_WITH(state.SetAllLEDsColor(Color::Red()),
                    Equals("the foot-bot state has no 'leds': add it to the controller's <actuators>"));
  CHECK_THROWS_AS(state.SetWheelsVelocity(1, 1), InputError);
  CHECK_THROWS_WITH(state.GetWheelsReading(), ContainsSubstring("'differential_steering'"));
  // Without wheels, ApplyState has nothing to stop.
  CHECK_NOTHROW(state.ApplyState());

  CCI_FootBotState empty;
  CHECK_THROWS_WITH(empty.GetProximityReadings(), ContainsSubstring("'footbot_proximity'"));
  CHECK_THROWS_AS(empty.Random(), LogicError);
}

TEST_CASE("foot-bot state: a device of the wrong type is an error", "[footbot_state]") {
  testing::TestController controller;
  CCI_LEDsActuator not_wheels;
  CCI_Controller::Wiring w;
  w.id = "fb9";
  w.actuators["differential_steering"] = &not_wheels;
  controller.Wire(std::move(w));
  CHECK_THROWS_WITH(CCI_FootBotState(controller), ContainsSubstring("differential_steering"));
}

TEST_CASE("foot-bot state: LED and payload indices are checked", "[footbot_state]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  CHECK(state.NumLEDs() == 12);
  CHECK_THROWS_WITH(state.SetLEDColor(12, Color::Red()), ContainsSubstring("LED index 12 out of range"));
  CHECK_THROWS_WITH(state.SetRangeAndBearingByte(10, 1), ContainsSubstring("byte 10 out of range"));
}

TEST_CASE("foot-bot state: a later write wins, and only where it writes", "[footbot_state]") {
  testing::FootBotRig rig;
  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  // "Earlier behavior": wheels and LED 0.  "Later behavior": wheels only.
  state.SetWheelsVelocity(1, 1);
  state.SetLEDColor(0, Color::Green());
  state.SetWheelsVelocity(-2, 2);
  REQUIRE(state.GetDesiredWheels());
  CHECK(state.GetDesiredWheels()->left_cm_s == -2);
  CHECK(state.GetDesiredLEDColor(0) == Color::Green());
  CHECK_FALSE(state.GetDesiredLEDColor(1));

  // The same rule through OverrideDesires (combiners).
  CCI_FootBotState later = state;
  later.ClearDesires();
  later.SetLEDColor(1, Color::Blue());
  state.OverrideDesires(later);
  CHECK(state.GetDesiredWheels()->right_cm_s == 2);      // later did not write wheels: kept
  CHECK(state.GetDesiredLEDColor(0) == Color::Green());  // kept
  CHECK(state.GetDesiredLEDColor(1) == Color::Blue());   // taken
}

TEST_CASE("foot-bot state: copies are independent and allocation-free", "[footbot_state]") {
  testing::FootBotRig rig;
  rig.omni_camera.Enable();
  rig.omni_camera.Set() = {{Color::Red(), math::Radians(0.5), 0.3}};
  CCI_FootBotState state = rig.MakeState();
  state.ReadState();
  state.SetWheelsVelocity(5, 5);

#if SWARMANOID_COUNT_ALLOCATIONS
  g_allocations = 0;
  g_count_allocations = true;
#endif
  CCI_FootBotState copy = state;
  copy.SetWheelsVelocity(-7, 7);
  copy.SetLEDColor(4, Color::White());
  copy = state;  // assignment too
  copy.SetWheelsVelocity(-7, 7);
#if SWARMANOID_COUNT_ALLOCATIONS
  g_count_allocations = false;
  CHECK(g_allocations == 0);
  // The counter does count (so the check above can fail).
  g_count_allocations = true;
  auto probe = std::make_unique<int>(1);
  g_count_allocations = false;
  CHECK(g_allocations == 1);
#endif
  static_assert(std::is_trivially_copyable_v<CCI_FootBotState::Blobs>);

  // Nothing of the copy leaks into the original...
  CHECK(state.GetDesiredWheels()->left_cm_s == 5);
  CHECK_FALSE(state.GetDesiredLEDColor(4));
  state.ApplyState();
  CHECK(rig.wheels.LeftVelocity() == 5);
  // ...and the copy has the same snapshot.
  CHECK(copy.GetOmnidirectionalCameraBlobs().size() == 1);
  CHECK(copy.GetOmnidirectionalCameraBlobs()[0].distance_m == 0.3);
  CHECK(&copy.Random() == &state.Random());  // one stream per robot
}
