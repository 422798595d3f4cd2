// The WarnObstacle example of docs/behaviors.md does what the page says: beside obstacle
// avoidance, with its default threshold, a robot's LEDs turn red while an obstacle is close and
// go back off once it is not.
#include <unistd.h>

#include <map>

#include "integration/harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

TEST_CASE("the WarnObstacle example: red while an obstacle is close, off again after") {
  auto doc = ConfigDocument::LoadFile(std::string(SWARMANOID_SOURCE_DIR) + "/experiments/warn_obstacle.xml");
  // The poses go to the test's temporary folder, under a name of this process.
  doc.ApplyOverride("visualization/text/@file=warn_obstacle_test_" + std::to_string(getpid()) + ".csv");
  sim::Simulation s;
  s.Load(doc, WithTestOutputs({}));
  std::map<std::string, int> red_ticks, off_after_red;
  for (int t = 0; t < 300; ++t) {
    s.Step();
    for (const auto* robot : s.GetSpace().Robots()) {
      const Color c = robot->leds->leds.front().color;
      INFO("tick " << s.Tick() << " robot " << robot->Id());
      REQUIRE((c == Color::Red() || c == Color::Black()));
      // Every LED of the ring shows the same.
      for (const auto& led : robot->leds->leds) CHECK(led.color == c);
      if (c == Color::Red()) ++red_ticks[robot->Id()];
      else if (red_ticks.count(robot->Id())) ++off_after_red[robot->Id()];
    }
  }
  // Robots meet walls, pillars and each other in 30 s: most warn at some point, and each one
  // that warned is off again afterwards (LEDs nobody sets would keep their red).
  CHECK(red_ticks.size() >= 10);
  for (const auto& [id, ticks] : red_ticks) {
    INFO(id << " red for " << ticks << " ticks");
    CHECK(off_after_red[id] > 0);
    CHECK(ticks < 300);
  }
}
