// The robots' device tables and what is derived from them: the states' enums, names and
// lookup, the test rigs, the HIL codec tables.
#include <catch2/catch_test_macros.hpp>

#include <set>
#include <string>
#include <string_view>

#include "common/hil/device_codec.h"
#include "common/robots/footbot/footbot_hil.h"
#include "common/robots/eyebot/ci_eyebot_state.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "common/robots/handbot/ci_handbot_state.h"
#include "unit/eyebot_rig.h"
#include "unit/footbot_rig.h"
#include "unit/handbot_rig.h"

using namespace swarmanoid;

namespace {

// Every device of a full rig is found by the state, under its row's name.
template <typename Rig, typename State>
void CheckFullRig() {
  Rig rig;
  State state = rig.MakeState();
  for (std::size_t i = 0; i < State::kNumDevices; ++i) {
    const auto d = static_cast<typename State::Device>(i);
    INFO(State::DeviceName(d));
    CHECK(state.Has(d));
    CHECK((State::IsSensor(d) ? rig.controller.HasSensor(State::DeviceName(d))
                              : rig.controller.HasActuator(State::DeviceName(d))));
  }
}

#define NAME_OF_ROW(id, name, type, member) names.insert(name);

std::set<std::string> AllRowNames() {
  std::set<std::string> names;
  SWARMANOID_FOOTBOT_DEVICES(NAME_OF_ROW, NAME_OF_ROW)
  SWARMANOID_HANDBOT_DEVICES(NAME_OF_ROW, NAME_OF_ROW)
  SWARMANOID_EYEBOT_DEVICES(NAME_OF_ROW, NAME_OF_ROW)
  return names;
}

}  // namespace

TEST_CASE("device tables: the state's ids, names and kinds follow the rows", "[device_table]") {
  using D = CCI_FootBotState::Device;
  CHECK(std::string_view(CCI_FootBotState::DeviceName(D::kProximity)) == "footbot_proximity");
  CHECK(std::string_view(CCI_FootBotState::DeviceName(D::kWheelsSensor)) == "differential_steering");
  CHECK(std::string_view(CCI_FootBotState::DeviceName(D::kWheels)) == "differential_steering");
  // Sensors first, whatever the order of the rows.
  CHECK(CCI_FootBotState::IsSensor(D::kTurretTorque));
  CHECK_FALSE(CCI_FootBotState::IsSensor(D::kWheels));
  CHECK(FootBotDevices::kNumSensors == static_cast<std::size_t>(D::kWheels));
  CHECK(CCI_FootBotState::kNumDevices == FootBotDevices::Rows::kSize);
  CHECK(std::string_view(FootBotDevices::kRobot) == "foot-bot");
  CHECK(std::string_view(HandBotDevices::kRobot) == "hand-bot");
  CHECK(std::string_view(EyeBotDevices::kRobot) == "eye-bot");
}

TEST_CASE("device tables: a rig holds and wires every row, and the state finds each", "[device_table]") {
  CheckFullRig<testing::FootBotRig, CCI_FootBotState>();
  CheckFullRig<testing::HandBotRig, CCI_HandBotState>();
  CheckFullRig<testing::EyeBotRig, CCI_EyeBotState>();
}

TEST_CASE("device tables: the HIL codec tables are the rows with a codec, each name once", "[device_table][hil]") {
  const auto rows = AllRowNames();
  std::set<std::string> sensors, actuators;
  for (const auto& c : hil::SensorCodecs()) {
    CHECK(rows.count(std::string(c.name)) == 1);
    CHECK(sensors.insert(std::string(c.name)).second);
  }
  for (const auto& c : hil::ActuatorCodecs()) {
    CHECK(rows.count(std::string(c.name)) == 1);
    CHECK(actuators.insert(std::string(c.name)).second);
  }
  CHECK(sensors == std::set<std::string>{"footbot_proximity", "footbot_motor_ground", "footbot_light",
                                         "differential_steering", "battery", "positioning"});
  CHECK(actuators == std::set<std::string>{"differential_steering", "leds", "footbot_beacon"});
  CHECK(hil::FindSensorCodec("footbot_proximity")->code == hil::HilCodec<CCI_FootBotProximitySensor>::kCode);
  // The robot side makes the open form of the row's interface.
  auto device = hil::FindSensorCodec("battery")->make();
  CHECK(dynamic_cast<OpenSensor<CCI_BatterySensor>*>(device.get()) != nullptr);
}
