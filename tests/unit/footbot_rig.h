#pragma once
// Hand-made robots for unit tests, no simulator: fake devices whose readings a test sets, wired
// into a controller the way a host would. A test sets readings, calls state.ReadState(), steps
// behaviors, calls state.ApplyState() and checks what the actuators were told.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_footbot_state.h"
#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/control_interface/ci_footbot_base_ground_sensor.h"
#include "common/control_interface/ci_footbot_beacon_actuator.h"
#include "common/control_interface/ci_footbot_distance_scanner_actuator.h"
#include "common/control_interface/ci_footbot_distance_scanner_sensor.h"
#include "common/control_interface/ci_footbot_gripper_actuator.h"
#include "common/control_interface/ci_footbot_light_sensor.h"
#include "common/control_interface/ci_footbot_motor_ground_sensor.h"
#include "common/control_interface/ci_footbot_proximity_sensor.h"
#include "common/control_interface/ci_footbot_turret_actuator.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"

namespace swarmanoid::testing {

struct FakeProximity : CCI_FootBotProximitySensor {
  Readings& Set() { return readings_; }
};
struct FakeMotorGround : CCI_FootBotMotorGroundSensor {
  Readings& Set() { return readings_; }
};
struct FakeBaseGround : CCI_FootBotBaseGroundSensor {
  Readings& Set() { return readings_; }
};
struct FakeLight : CCI_FootBotLightSensor {
  Readings& Set() { return readings_; }
};
struct FakeOmniCamera : CCI_ColoredBlobOmnidirectionalCameraSensor {
  std::vector<ColoredBlob>& Set() { return blobs_; }
};
struct FakeCeilingCamera : CCI_ColoredBlobPerspectiveCameraSensor {
  std::vector<ColoredBlob>& Set() { return blobs_; }
};
struct FakeRabSensor : CCI_RangeAndBearingSensor {
  std::vector<Packet>& Set() { return packets_; }
};
struct FakeScanner : CCI_FootBotDistanceScannerSensor {
  std::vector<Reading>& SetShort() { return short_range_; }
  std::vector<Reading>& SetLong() { return long_range_; }
};
struct FakeGripperSensor : CCI_FootBotGripperSensor {
  Reading& Set() { return reading_; }
};
struct FakeTurretEncoder : CCI_FootBotTurretEncoderSensor {
  void Set(math::Radians r) { rotation_ = r; }
};
struct FakeWheelsSensor : CCI_DifferentialSteeringSensor {
  Reading& Set() { return reading_; }
};
struct FakeBattery : CCI_BatterySensor {
  Reading& Set() { return reading_; }
};
struct FakePositioning : CCI_PositioningSensor {
  Reading& Set() { return reading_; }
};

// A controller that does nothing itself: states are built from it.
class TestController : public CCI_Controller {
 public:
  void Init(const ConfigNode&) override {}
  void ControlStep() override {}
};

// A foot-bot with every device (minus those named in `without`), wired into `controller`.
class FootBotRig {
 public:
  explicit FootBotRig(std::set<std::string> without = {}, std::uint64_t seed = 42)
      : without_(std::move(without)), seed_(seed) {
    leds.Resize(12);
    WireInto(controller);
  }

  // Wires these devices into any controller (a behavior controller under test, say).
  void WireInto(CCI_Controller& c) {
    CCI_Controller::Wiring w;
    w.id = "fb0";
    w.random = RandomStream(seed_, "fb0/controller");
    w.plugins = plugins;
    auto sensor = [&](const char* name, CCI_Sensor& s) {
      if (!without_.count(name)) w.sensors[name] = &s;
    };
    auto actuator = [&](const char* name, CCI_Actuator& a) {
      if (!without_.count(name)) w.actuators[name] = &a;
    };
    sensor("footbot_proximity", proximity);
    sensor("footbot_motor_ground", motor_ground);
    sensor("footbot_base_ground", base_ground);
    sensor("footbot_light", light);
    sensor("colored_blob_omnidirectional_camera", omni_camera);
    sensor("colored_blob_perspective_camera", ceiling_camera);
    sensor("range_and_bearing", rab_sensor);
    sensor("footbot_distance_scanner", scanner_sensor);
    sensor("footbot_gripper", gripper_sensor);
    sensor("footbot_turret_encoder", turret_encoder);
    sensor("differential_steering", wheels_sensor);
    sensor("battery", battery);
    sensor("positioning", positioning);
    actuator("differential_steering", wheels);
    actuator("leds", leds);
    actuator("footbot_beacon", beacon);
    actuator("footbot_gripper", gripper);
    actuator("footbot_turret", turret);
    actuator("range_and_bearing", rab_actuator);
    actuator("footbot_distance_scanner", scanner);
    c.Wire(std::move(w));
  }

  CCI_FootBotState MakeState() { return CCI_FootBotState(controller); }

  // Sets every proximity reading to 0, then `value` on sensor `index`.
  void SetOnlyProximity(std::size_t index, double value) {
    for (auto& r : proximity.Set()) r.value = 0.0;
    proximity.Set()[index].value = value;
  }

  // The registry behavior controllers find behaviors in (null: none), for WireInto.
  const PluginRegistry* plugins = nullptr;
  TestController controller;
  FakeProximity proximity;
  FakeMotorGround motor_ground;
  FakeBaseGround base_ground;
  FakeLight light;
  FakeOmniCamera omni_camera;
  FakeCeilingCamera ceiling_camera;
  FakeRabSensor rab_sensor;
  FakeScanner scanner_sensor;
  FakeGripperSensor gripper_sensor;
  FakeTurretEncoder turret_encoder;
  FakeWheelsSensor wheels_sensor;
  FakeBattery battery;
  FakePositioning positioning;
  CCI_DifferentialSteeringActuator wheels;
  CCI_LEDsActuator leds;
  CCI_FootBotBeaconActuator beacon;
  CCI_FootBotGripperActuator gripper;
  CCI_FootBotTurretActuator turret;
  CCI_RangeAndBearingActuator rab_actuator;
  CCI_FootBotDistanceScannerActuator scanner;

 private:
  std::set<std::string> without_;
  std::uint64_t seed_;
};

}  // namespace swarmanoid::testing
