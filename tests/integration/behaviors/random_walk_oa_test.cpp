// experiments/random_walk_oa.xml: the behavior-controller diffusion spreads the swarm out of its
// starting pack and keeps it off walls, pillars and each other.
#include <cmath>

#include "common/configuration/config_node.h"
#include "integration/harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

TEST_CASE("random walk with obstacle avoidance spreads the swarm and avoids contact") {
  auto doc = ConfigDocument::LoadFile("experiments/random_walk_oa.xml");
  doc.ApplyOverride("visualization/text/@file=" +
                    (std::filesystem::temp_directory_path() / "random_walk_oa_test.csv").string());
  sim::Simulation s;
  s.Load(doc, WithTestOutputs({}));
  const auto& space = s.GetSpace();
  const auto& robots = space.Robots();
  REQUIRE(robots.size() == 20);

  std::vector<math::Vector2> start;
  for (const auto* r : robots) start.push_back(r->body.position.head<2>());
  auto spread = [&] {
    math::Vector2 mean(0, 0);
    for (const auto* r : robots) mean += r->body.position.head<2>();
    mean /= static_cast<double>(robots.size());
    double sum = 0;
    for (const auto* r : robots) sum += (r->body.position.head<2>() - mean).squaredNorm();
    return std::sqrt(sum / static_cast<double>(robots.size()));
  };
  const double initial_spread = spread();

  // Contact: a body within 5 mm of a robot's rim.
  std::size_t contacts = 0, samples = 0;
  std::vector<std::uint32_t> near;
  while (!s.IsFinished()) {
    s.Step();
    for (const auto* r : robots) {
      near.clear();
      const math::Vector2 p = r->body.position.head<2>();
      space.GatherNear(p, 0.1, near);
      bool touching = false;
      for (std::uint32_t b : near)
        if (space.Body(b).entity != r->Index() && sim::Space::DiscHits(space.Body(b), p, 0.085 + 0.005)) touching = true;
      contacts += touching;
      ++samples;
    }
  }
  REQUIRE(s.Tick() == 1200);
  INFO("initial spread " << initial_spread << " m, final " << spread() << " m, contact fraction "
                         << static_cast<double>(contacts) / static_cast<double>(samples));
  CHECK(spread() > 2.5 * initial_spread);
  CHECK(static_cast<double>(contacts) / static_cast<double>(samples) < 0.02);
  // Every robot left its place in the pack; on average they went far.
  double mean_displacement = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const double d = (robots[i]->body.position.head<2>() - start[i]).norm();
    INFO(robots[i]->Id());
    CHECK(d > 0.2);
    mean_displacement += d / static_cast<double>(robots.size());
  }
  CHECK(mean_displacement > 1.0);
  s.Finish();
}
