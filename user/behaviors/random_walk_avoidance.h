#pragma once
// RandomWalkAvoidance: random walk, then obstacle avoidance, in sequence. The random walk always
// drives the wheels; obstacle avoidance overrides them only when it sees an obstacle (diffusion).
// Parameters: those of RandomWalk and ObstacleAvoidance (prefixes random_walk, obstacle_avoidance).
#include "common/behavioral_toolkit/ci_sequence_behavior.h"
#include "user/behaviors/obstacle_avoidance.h"
#include "user/behaviors/random_walk.h"

namespace swarmanoid::behaviors {

class RandomWalkAvoidance : public CCI_SequenceBehavior<CCI_FootBotState> {
 public:
  RandomWalkAvoidance();
  RandomWalk& Walk() { return walk_; }
  ObstacleAvoidance& Avoidance() { return avoidance_; }
  // The walk's report, then the avoidance's.
  void Report(BehaviorReport& report) const override;

 private:
  RandomWalk& walk_;
  ObstacleAvoidance& avoidance_;
};

}  // namespace swarmanoid::behaviors
