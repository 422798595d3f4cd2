#pragma once
// RandomWalk: rotate in place for t_r ticks in direction d, then go straight for t_t ticks at
// speed v, then draw again. (v, t_r, t_t, d) are drawn uniformly, in that order, from the robot's
// random stream: v in [min_speed, max_speed), t_r and t_t in their integer intervals (both ends
// included), d = left or right with probability 1/2 each.
//
// Parameters (prefix "random_walk"): min_speed, max_speed (cm/s), min_rotation_ticks,
// max_rotation_ticks, min_straight_ticks, max_straight_ticks (ticks), rotation_speed (cm/s, the
// wheels' speed while rotating).
#include <cstdint>

#include "user/behaviors/footbot_behavior.h"

namespace swarmanoid::behaviors {

class RandomWalk : public PrefixedBehavior {
 public:
  struct Params {
    double min_speed_cm_s = 5.0;
    double max_speed_cm_s = 10.0;
    std::uint64_t min_rotation_ticks = 0;
    std::uint64_t max_rotation_ticks = 20;
    std::uint64_t min_straight_ticks = 10;
    std::uint64_t max_straight_ticks = 50;
    double rotation_speed_cm_s = 5.0;
  };
  // One draw.
  struct Draw {
    double speed_cm_s = 0.0;         // straight-phase speed, cm/s
    std::uint64_t rotation_ticks = 0;
    std::uint64_t straight_ticks = 0;
    int direction = 1;               // +1 counter-clockwise (left), -1 clockwise (right)
  };
  enum class Phase { kRotating, kStraight };

  explicit RandomWalk(std::string prefix = "random_walk");

  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  void Reset() override;
  std::vector<ParameterSpec> Parameters() const override;

  void SetParams(const Params& params);  // InputError on inverted or negative intervals
  const Params& GetParams() const { return params_; }
  const Draw& LastDraw() const { return draw_; }
  Phase CurrentPhase() const { return rotation_left_ > 0 ? Phase::kRotating : Phase::kStraight; }
  // phase ("rotating", "straight"), and the last draw: speed (cm/s), rotation_ticks,
  // straight_ticks, direction (+1 left, -1 right).
  void Report(BehaviorReport& report) const override;

 private:
  Params params_;
  Draw draw_;
  std::uint64_t rotation_left_ = 0;  // ticks
  std::uint64_t straight_left_ = 0;  // ticks
};

}  // namespace swarmanoid::behaviors
