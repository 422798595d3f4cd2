// Bad device and entity inputs: one message naming the file, the line and the element. And the
// query command lists every foot-bot device with its parameters.
#include "integration/devices/devices_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

// The controllers are on line 3, the arena's content on line 5.
std::string With(const std::string& sensors, const std::string& arena, const std::string& extra = "",
                 const std::string& actuators = "") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, actuators, sensors) + "</controllers>";
  e.arena = arena + FootBot("fb0", "0,0,0", 0, "c");
  e.extra = extra;
  return e.Text();
}

}  // namespace

TEST_CASE("a camera without an LED medium says which medium to add") {
  const std::string msg = LoadError(With("<colored_blob_omnidirectional_camera/>", ""));
  CHECK_THAT(msg, ContainsSubstring("test.xml:3: <colored_blob_omnidirectional_camera>"));
  CHECK_THAT(msg, ContainsSubstring("needs a <led> medium: add <media><led id=\"leds\"/></media>"));
}

TEST_CASE("a medium's id with a typo gets a suggestion") {
  const std::string msg = LoadError(With(R"(<colored_blob_perspective_camera medium="led"/>)", "",
                                         R"(<media><led id="leds"/></media>)"));
  CHECK_THAT(msg, ContainsSubstring("test.xml:3: <colored_blob_perspective_camera> attribute 'medium'"));
  CHECK_THAT(msg, ContainsSubstring("did you mean 'leds'?"));
  const std::string rab = LoadError(With("", "", "", "<range_and_bearing/>"));
  CHECK_THAT(rab, ContainsSubstring("test.xml:3: <range_and_bearing>"));
  CHECK_THAT(rab, ContainsSubstring("<range_and_bearing id=\"rab\"/>"));
}

TEST_CASE("a ground sensor without a floor says how to add one") {
  const std::string msg = LoadError(With("<footbot_motor_ground/>", ""));
  CHECK_THAT(msg, ContainsSubstring("test.xml:3: <footbot_motor_ground>"));
  CHECK_THAT(msg, ContainsSubstring("needs a floor: add <floor"));
}

TEST_CASE("bad floors and lights are refused at their line") {
  CHECK_THAT(LoadError(With("", R"(<floor id="f" source="picture"/>)")),
             ContainsSubstring("test.xml:5: <floor> attribute 'source': expected source color, image, pattern or loop_functions, found \"picture\""));
  CHECK_THAT(LoadError(With("", R"(<floor id="f" source="color" checkerboard="0.5"/>)")),
             ContainsSubstring("test.xml:5: <floor> attribute 'checkerboard': unknown attribute"));
  CHECK_THAT(LoadError(With("", "<floor id=\"f\" source=\"pattern\">\n<rectangle center=\"0,0\" size=\"0,1\"/></floor>")),
             ContainsSubstring("test.xml:6: <rectangle> attribute 'size': expected a size > 0 in x and y"));
  CHECK_THAT(LoadError(With("", R"(<floor id="f"/><floor id="g"/>)")),
             ContainsSubstring("test.xml:5: <floor>: 'g' is a second floor"));
  CHECK_THAT(LoadError(With("", R"(<floor id="f" source="image" path="no_such.png"/>)")),
             ContainsSubstring("test.xml:5: <floor> attribute 'path': cannot read the PNG image"));
  CHECK_THAT(LoadError(With("", R"(<light id="l" intensity="-1"><body position="0,0,1"/></light>)")),
             ContainsSubstring("test.xml:5: <light> attribute 'intensity'"));
  CHECK_THAT(LoadError(With("", R"(<light id="l"/>)")), ContainsSubstring("test.xml:5: <light>: missing required element <body>"));
  CHECK_THAT(LoadError(With(R"(<footbot_light half_distance="0"/>)", R"(<light id="l"><body position="0,0,1"/></light>)")),
             ContainsSubstring("test.xml:3: <footbot_light> attribute 'half_distance'"));
}

TEST_CASE("a duplicate medium id is refused") {
  CHECK_THAT(LoadError(With("", "", R"(<media><led id="m"/><range_and_bearing id="m"/></media>)")),
             ContainsSubstring("<range_and_bearing> attribute 'id': duplicate medium id 'm'"));
}

TEST_CASE("swarmanoid query footbot lists every foot-bot device with its parameters") {
  std::string out;
  REQUIRE(RunCli("query footbot", &out) == 0);
  for (const char* device :
       {"footbot_proximity:default", "footbot_motor_ground:default", "footbot_base_ground:default",
        "footbot_light:default", "footbot_distance_scanner:default", "colored_blob_omnidirectional_camera:default",
        "colored_blob_perspective_camera:default", "range_and_bearing:default", "footbot_turret_encoder:default",
        "footbot_turret_torque:default", "footbot_gripper:default", "differential_steering:default", "battery:default",
        "positioning:default", "leds:default", "footbot_beacon:default", "footbot_turret:default"})
    CHECK_THAT(out, ContainsSubstring(device));
  for (const char* parameter : {"noise_level", "noise_std_dev", "field_of_view", "packet_drop_prob", "half_distance",
                                "samples_per_tick", "max_rpm", "threshold", "reach", "idle_discharge"})
    CHECK_THAT(out, ContainsSubstring(parameter));
}

TEST_CASE("a device no table of the robot lists is refused, naming the robots that carry it") {
  // Wheels on a hand-bot: only the robots whose device tables list differential_steering carry it.
  Experiment e;
  e.controllers = R"(<controllers>
  <test_wheels_controller id="c" library="libtest_controllers">
    <actuators><differential_steering/></actuators>
  </test_wheels_controller></controllers>)";
  e.arena = R"(<hand-bot id="hb0"><body position="0,0,0"/><controller config="c"/></hand-bot>)";
  e.engines = R"(<physics_engines><ode id="ode"/></physics_engines>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:5: <differential_steering>: the hand-bot 'hb0' (line 8) has no actuator "
                                    "<differential_steering>; it is a device of: "));
  const std::string named = msg.substr(msg.find("it is a device of: "));
  CHECK_THAT(named, ContainsSubstring("foot-bot") && !ContainsSubstring("hand-bot"));
  // And query says who carries a shared device.
  std::string out;
  REQUIRE(RunCli("query range_and_bearing", &out) == 0);
  const auto at = out.find("robots:");
  REQUIRE(at != std::string::npos);
  const std::string carriers = out.substr(at, out.find('\n', at) - at);
  for (const char* robot : {"foot-bot", "hand-bot", "eye-bot"}) CHECK_THAT(carriers, ContainsSubstring(robot));
}
