// Every bad input of the core issue: one message naming the file, the line and the element,
// thrown before the first tick. Each test asserts the message, line number included.
#include "integration/harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

TEST_CASE("malformed XML names the file and the line") {
  const std::string msg = LoadError("<swarmanoid-configuration>\n<framework>\n</frame>\n", "broken.xml");
  CHECK_THAT(msg, ContainsSubstring("broken.xml:2:"));  // TinyXML2 names the unclosed element's line
  CHECK_THAT(msg, ContainsSubstring("MISMATCHED_ELEMENT"));
  CHECK_THAT(msg, ContainsSubstring("malformed XML"));
}

TEST_CASE("the wrong root element is named") {
  const std::string msg = LoadError("<experiment/>\n");
  CHECK_THAT(msg, ContainsSubstring("test.xml:1: <experiment>"));
  CHECK_THAT(msg, ContainsSubstring("swarmanoid-configuration"));
}

TEST_CASE("a missing section is named") {
  Experiment e;
  e.engines = "";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:1: <swarmanoid-configuration>"));
  CHECK_THAT(msg, ContainsSubstring("missing required element <physics_engines>"));
}

TEST_CASE("an unknown element gets a suggestion") {
  Experiment e;
  e.extra = "<visualisation/>";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:14: <visualisation>"));
  CHECK_THAT(msg, ContainsSubstring("did you mean <visualization>?"));
}

TEST_CASE("an unknown attribute gets a suggestion") {
  Experiment e;
  e.arena = R"(<cylinder id="c" radious="0.2" height="0.5"><body position="1,1,0"/></cylinder>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:11: <cylinder> attribute 'radious': unknown attribute; did you mean 'radius'?"));
}

TEST_CASE("an unknown controller parameter is refused") {
  Experiment e;
  e.controllers = R"(<controllers><footbot_diffusion_controller id="fdc" library="libfootbot_diffusion">
<actuators><differential_steering/></actuators><sensors><footbot_proximity/></sensors>
<params alpha="7.5" velocty="5"/></footbot_diffusion_controller></controllers>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:5: <params> attribute 'velocty': unknown attribute; did you mean 'velocity'?"));
}

TEST_CASE("a value of the wrong type is refused, not read as 0") {
  Experiment e;
  e.framework = R"(<framework><experiment length="10" ticks_per_second="abc"/></framework>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:2: <experiment> attribute 'ticks_per_second': expected a finite number, found \"abc\""));
}

TEST_CASE("a vector with the wrong count is refused") {
  Experiment e;
  e.arena_attributes = R"(size="4,4" center="0,0,0.5")";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:10: <arena> attribute 'size': expected 3 comma-separated numbers (x,y,z), found \"4,4\""));
}

TEST_CASE("negative sizes and radii are refused") {
  Experiment e;
  e.arena = R"(<box id="b" size="1,-1,1"><body position="1,1,0"/></box>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:11: <box> attribute 'size': expected 3 positive numbers, found \"1,-1,1\""));
  e.arena = R"(<cylinder id="c" radius="-0.2" height="0.5"><body position="1,1,0"/></cylinder>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:11: <cylinder> attribute 'radius': expected a positive number, found -0.2"));
}

TEST_CASE("NaN is not a length") {
  Experiment e;
  e.arena = R"(<cylinder id="c" radius="nan" height="0.5"><body position="1,1,0"/></cylinder>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:11: <cylinder> attribute 'radius': expected a finite number, found \"nan\""));
  e.arena = R"(<foot-bot id="fb0"><body position="NaN,0,0"/><controller config="wc"/></foot-bot>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:11: <body> attribute 'position': expected 3 comma-separated finite numbers"));
}

TEST_CASE("zero ticks per second is refused") {
  Experiment e;
  e.framework = R"(<framework><experiment length="10" ticks_per_second="0"/></framework>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:2: <experiment> attribute 'ticks_per_second': expected a positive number, found 0"));
}

TEST_CASE("a robot placed inside an obstacle is refused") {
  Experiment e;
  e.arena = R"(<cylinder id="pillar" radius="0.2" height="0.5"><body position="0.1,0,0"/></cylinder>
<foot-bot id="fb0"><body position="0,0,0"/><controller config="wc"/></foot-bot>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:12: <foot-bot>"));
  CHECK_THAT(msg, ContainsSubstring("'fb0' at (0, 0, 0) overlaps 'pillar'"));
}

TEST_CASE("a robot placed inside another robot is refused") {
  Experiment e;
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0"/><controller config="wc"/></foot-bot>
<foot-bot id="fb1"><body position="0.1,0,0"/><controller config="wc"/></foot-bot>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:12: <foot-bot>"));
  CHECK_THAT(msg, ContainsSubstring("'fb1' at (0.1, 0, 0) overlaps 'fb0'"));
}

TEST_CASE("a robot outside the arena is refused") {
  Experiment e;
  e.arena = R"(<foot-bot id="fb0"><body position="5,0,0"/><controller config="wc"/></foot-bot>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:11: <foot-bot>: 'fb0' at (5, 0, 0) is outside the arena"));
}

TEST_CASE("a duplicate id is refused") {
  Experiment e;
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0"/><controller config="wc"/></foot-bot>
<foot-bot id="fb0"><body position="1,0,0"/><controller config="wc"/></foot-bot>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:12: <foot-bot> attribute 'id': duplicate id 'fb0'"));
}

TEST_CASE("an unknown controller config gets a suggestion") {
  Experiment e;
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0"/><controller config="wx"/></foot-bot>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:11: <controller> attribute 'config': unknown controller config 'wx'; did you mean 'wc'?"));
}

TEST_CASE("a library that does not exist lists every path tried") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libnope"/></controllers>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:3: <test_wheels_controller> attribute 'library': cannot load the library 'libnope'; tried:"));
  CHECK_THAT(msg, ContainsSubstring("libnope.so: no such file"));
}

TEST_CASE("a library without the registered name says what it registers") {
  Experiment e;
  e.controllers = R"(<controllers><footbot_difusion_controller id="wc" library="libfootbot_diffusion"/></controllers>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:3: <footbot_difusion_controller>: no controller type <footbot_difusion_controller> is registered by"));
  CHECK_THAT(msg, ContainsSubstring("it registers: footbot_diffusion_controller"));
}

TEST_CASE("a library that is not a plugin is refused") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libnot_a_plugin"/></controllers>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:3:"));
  CHECK_THAT(msg, ContainsSubstring("is not a swarmanoid plugin: it lacks the symbol swarmanoid_plugin_abi_version"));
}

TEST_CASE("a plugin of another ABI version is refused") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libwrong_abi"/></controllers>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:3:"));
  CHECK_THAT(msg, ContainsSubstring("was built for plugin ABI version 999"));
}

TEST_CASE("a sensor the robot does not have is refused") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<sensors><footbot_proximty implementation="default"/></sensors></test_wheels_controller></controllers>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:4: <footbot_proximty>: unknown sensor <footbot_proximty>; did you mean <footbot_proximity>?"));
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<sensors><footbot_proximity implementation="fancy"/></sensors></test_wheels_controller></controllers>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:4: <footbot_proximity> attribute 'implementation': the sensor <footbot_proximity> has no implementation 'fancy'; available: default"));
}

TEST_CASE("a controller asking for a device its XML does not configure is refused") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<sensors><footbot_proximity/></sensors></test_wheels_controller></controllers>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:3: <test_wheels_controller>: robot 'fb0': the controller's Init failed"));
  CHECK_THAT(msg, ContainsSubstring("the actuator 'differential_steering', which is not configured"));
}

TEST_CASE("a distribute block that cannot place its robots is refused") {
  Experiment e;
  e.arena = R"(<distribute>
  <position method="uniform" min="-0.5,-0.5,0" max="0.5,0.5,0"/>
  <orientation method="uniform" min="0,0,0" max="360,0,0"/>
  <entity quantity="200" max_trials="50"><foot-bot id="fb"><controller config="wc"/></foot-bot></entity>
</distribute>)";
  const std::string msg = LoadError(e.Text());
  CHECK_THAT(msg, ContainsSubstring("test.xml:11: <distribute>: cannot place 'fb"));
  CHECK_THAT(msg, ContainsSubstring("after 50 trials"));
}

TEST_CASE("a huge count is refused before anything is built") {
  Experiment e;
  e.arena = R"(<distribute>
  <position method="uniform" min="-1,-1,0" max="1,1,0"/>
  <orientation method="constant" values="0,0,0"/>
  <entity quantity="99999999999"><foot-bot id="fb"><controller config="wc"/></foot-bot></entity>
</distribute>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:14: <entity> attribute 'quantity': expected a quantity in [1, 10000000]"));
}

TEST_CASE("a controller that throws during Init names the robot") {
  Experiment e;
  e.controllers = R"(<controllers><test_throwing_controller id="tc" library="libtest_controllers"><params throw_at="0"/></test_throwing_controller></controllers>)";
  e.arena = R"(<foot-bot id="fb7"><body position="0,0,0"/><controller config="tc"/></foot-bot>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:3: <test_throwing_controller>: robot 'fb7': the controller's Init failed: cannot initialise (on purpose)"));
}

TEST_CASE("a controller that throws during a tick stops the run with the robot id") {
  Experiment e;
  e.controllers = R"(<controllers><test_throwing_controller id="tc" library="libtest_controllers"><params throw_at="5"/></test_throwing_controller></controllers>)";
  e.arena = R"(<foot-bot id="fb3"><body position="0,0,0"/><controller config="tc"/></foot-bot>)";
  auto simulation = Load(e.Text());
  for (int i = 0; i < 4; ++i) simulation->Step();
  try {
    simulation->Step();
    FAIL("expected the fifth tick to throw");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), ContainsSubstring("tick 5, robot fb3 (controller 'tc'), control step: boom at tick 5"));
  }
}

TEST_CASE("the command line exits non-zero with one clean message") {
  const std::string dir = std::filesystem::temp_directory_path() / "swarmanoid_bad_cli";
  std::filesystem::create_directories(dir);
  {
    std::ofstream out(dir + "/bad.xml");
    out << "<swarmanoid-configuration>\n  <framework>\n</swarmanoid-configuration>\n";
  }
  std::string output;
  CHECK(RunCli("run " + dir + "/bad.xml", &output) == 1);
  CHECK_THAT(output, ContainsSubstring("swarmanoid: error: " + dir + "/bad.xml:"));
  CHECK_THAT(output, ContainsSubstring("malformed XML"));
  CHECK(RunCli("run /nonexistent/file.xml", &output) == 1);
  CHECK_THAT(output, ContainsSubstring("/nonexistent/file.xml: cannot read the experiment file"));
  CHECK(RunCli("run", &output) == 2);
  CHECK(RunCli("frobnicate", &output) == 2);
  CHECK_THAT(output, ContainsSubstring("unknown command 'frobnicate'"));
  CHECK(RunCli("run experiments/diffusion.xml --threads abc", &output) == 2);
  CHECK_THAT(output, ContainsSubstring("--threads expects a non-negative integer, found 'abc'"));
  CHECK(RunCli("run experiments/diffusion.xml --set arena/@nosuch", &output) == 1);
  CHECK_THAT(output, ContainsSubstring("--set arena/@nosuch: expected path/to/element/@attribute=value"));
  CHECK(RunCli("run experiments/diffusion.xml --set arena/nothing/@size=1", &output) == 1);
  CHECK_THAT(output, ContainsSubstring("no element matches 'nothing'"));
}
