// experiments/follow_led_chain.xml: a foot-bot follows a chain of LEDs on the ceiling, white,
// then green, then cyan, then white again (next(cyan) = white), seen through its upward camera,
// round and round.
#include "common/configuration/config_node.h"
#include "integration/harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

TEST_CASE("a foot-bot follows the LED chain on the ceiling, round and round") {
  auto doc = ConfigDocument::LoadFile("experiments/follow_led_chain.xml");
  const std::string tag = std::to_string(getpid());
  doc.ApplyOverride("visualization/text/@file=" +
                    (std::filesystem::temp_directory_path() / ("follow_led_chain_test_" + tag + ".csv")).string());
  doc.ApplyOverride("visualization/text/@states_file=" +
                    (std::filesystem::temp_directory_path() / ("follow_led_chain_test_states_" + tag + ".csv")).string());
  sim::Simulation s;
  s.Load(doc, WithTestOutputs({}));
  const sim::Entity& robot = *s.GetSpace().Find("fb0");
  const math::Vector2 chain[3] = {{0.6, 0.0}, {1.3, 0.4}, {2.0, 0.0}};
  // The LEDs the robot came within 0.3 m of (on the ground), in order, each visit once.
  std::vector<int> visits;
  std::vector<std::uint64_t> ticks;
  while (!s.IsFinished()) {
    s.Step();
    const math::Vector2 p = robot.body.position.head<2>();
    for (int i = 0; i < 3; ++i)
      if ((p - chain[i]).norm() < 0.3 && (visits.empty() || visits.back() != i)) {
        visits.push_back(i);
        ticks.push_back(s.Tick());
      }
  }
  std::ostringstream seen;
  for (std::size_t k = 0; k < visits.size(); ++k) seen << visits[k] << "@" << ticks[k] << " ";
  INFO("visits (0 white, 1 green, 2 cyan): " << seen.str() << "; final position " << robot.body.position.transpose());
  // In the chain's order, and past cyan on to white again: at least two full rounds.
  REQUIRE(visits.size() >= 6);
  for (std::size_t k = 0; k < visits.size(); ++k) CHECK(visits[k] == static_cast<int>(k % 3));
  s.Finish();
}
