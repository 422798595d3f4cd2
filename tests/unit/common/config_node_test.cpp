#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cstdint>

#include "common/configuration/config_node.h"

using namespace swarmanoid;
using Catch::Matchers::Equals;

TEST_CASE("config node: typed getters are checked and errors carry file and line", "[config]") {
  auto doc = ConfigDocument::Parse(
      "<root>\n"
      "  <robot radius=\"abc\" count=\"300\" ok=\"0.5\" color=\"cyan\"\n"
      "         radious=\"1\"/>\n"
      "</root>",
      "exp.argos");
  const ConfigNode robot = doc.Root().RequiredChild("robot");
  CHECK(robot.Get<double>("ok") == 0.5);
  CHECK(robot.Get<Color>("color") == Color::Cyan());
  CHECK(robot.Get<double>("missing", 2.0) == 2.0);
  CHECK_THROWS_WITH(robot.Get<double>("radius"),
                    Equals("exp.argos:2: <robot> attribute 'radius': expected a finite number, found \"abc\""));
  CHECK_THROWS_WITH(robot.Get<std::uint8_t>("count"),
                    Equals("exp.argos:2: <robot> attribute 'count': expected an integer in [0, 255], found \"300\""));
  CHECK_THROWS_WITH(robot.CheckAttributes({"radius", "count", "ok", "color"}),
                    Equals("exp.argos:2: <robot> attribute 'radious': unknown attribute; did you mean 'radius'?"));
  try {
    robot.GetInRange("ok", 0.1, 0.0, 0.25);
    FAIL("expected an error");
  } catch (const ConfigError& e) {
    CHECK(e.Line() == 2);
    CHECK(e.Attribute() == "ok");
  }
}

TEST_CASE("colours: names and r,g,b", "[color]") {
  CHECK(Color::Parse("green") == Color::Green());
  CHECK(Color::Parse("10,20,30") == Color{10, 20, 30});
  CHECK_FALSE(Color::Parse("10,20"));
  CHECK_FALSE(Color::Parse("10,20,300"));
  CHECK_FALSE(Color::Parse("grene"));
  CHECK(Color::Cyan().ToString() == "cyan");
  CHECK((Color{1, 2, 3}).ToString() == "1,2,3");
}
