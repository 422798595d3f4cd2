#include "user/behaviors/random_walk_avoidance.h"

namespace swarmanoid::behaviors {

// Order matters: the later behavior wins where both write.
RandomWalkAvoidance::RandomWalkAvoidance()
    : CCI_SequenceBehavior("random_walk_avoidance"),
      walk_(Add(std::make_unique<RandomWalk>())),
      avoidance_(Add(std::make_unique<ObstacleAvoidance>())) {}

void RandomWalkAvoidance::Report(BehaviorReport& report) const {
  walk_.Report(report);
  avoidance_.Report(report);
}

}  // namespace swarmanoid::behaviors
