#pragma once
// ObstacleAvoidance: turns away from what the proximity ring sees. Two methods:
//
//   dummy   the strongest reading above `threshold` is the obstacle; turn in place away from it
//           (obstacle on the left, angle > 0: turn right) at `speed`;
//   vector  sum the readings as vectors (value along each sensor's angle), filter the sum
//           (FilterVector, alpha and window), and when its length exceeds `threshold` the
//           obstacle is in its direction: drive along the opposite (SetWheelsSpeedFromVector, no
//           reverse) at `speed`.
//
// It writes nothing when no obstacle is seen, so that in a sequence it only overrides the
// behaviors before it near obstacles. After each step it reports whether it saw an obstacle and
// at which angle.
//
// The activation area (thesis §5.4.2, Fig. 5.6) says which readings it considers: the sensors
// whose direction is within activation_half_angle of activation_centre (robot frame); the
// others are discarded. The default, 180 degrees, considers the whole ring. A foot-bot gripped
// to the hand-bot discards the section facing it:
//
//                 the gripper, facing the hand-bot
//               \   discarded: within   /
//                 \  `mask` of it     /
//                   \      |       /
//        considered   ----( o )----   considered
//                            |
//                            c: the gripper's direction + 180 degrees,
//                               half-angle h = 180 degrees - mask
//
// Parameters (prefix "obstacle_avoidance"): method (dummy | vector), threshold (proximity units,
// [0, 1] for dummy), speed (cm/s), alpha (in (0, 1)), window (ticks; vector only),
// activation_centre and activation_half_angle (degrees).
#include <string>

#include "user/behaviors/filter_vector.h"
#include "user/behaviors/footbot_behavior.h"

namespace swarmanoid::behaviors {

class ObstacleAvoidance : public PrefixedBehavior {
 public:
  enum class Method { kDummy, kVector };
  struct Params {
    Method method = Method::kVector;
    double threshold = 0.1;      // proximity units: a reading (dummy) or the filtered sum's length
    double speed_cm_s = 10.0;    // cm/s
    double alpha = 0.5;          // vector filter recency factor
    std::size_t window = 5;      // vector filter window, ticks
    // The activation area: readings within half_angle of centre count (robot frame).
    math::Radians activation_centre = math::Radians(0.0);        // rad
    math::Radians activation_half_angle = math::Radians(math::kPi);  // rad; pi: every sensor
  };

  explicit ObstacleAvoidance(std::string prefix = "obstacle_avoidance");

  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  void Reset() override;
  std::vector<ParameterSpec> Parameters() const override;

  void SetParams(const Params& params);
  const Params& GetParams() const { return params_; }
  // Changes the activation area at run time (a gripped robot's body turns under its gripper).
  void SetActivationArea(math::Radians centre, math::Radians half_angle);
  // Whether the reading at `angle` (robot frame) is in the activation area.
  bool Considers(math::Radians angle) const;
  // The vector method's filter (its alpha and window may be changed at run time).
  FilterVector& Filter() { return filter_; }

  bool ObstacleSeen() const { return seen_; }
  // Direction of the obstacle (robot frame, CCW from the front); meaningful when seen.
  math::Radians ObstacleAngle() const { return angle_; }
  // obstacle_seen, obstacle_angle (rad).
  void Report(BehaviorReport& report) const override;

 private:
  void StepDummy(CCI_FootBotState& state);
  void StepVector(CCI_FootBotState& state);

  Params params_;
  FilterVector filter_;
  bool seen_ = false;
  math::Radians angle_;
};

}  // namespace swarmanoid::behaviors
