#pragma once
// footbot_diffusion — random walk with obstacle avoidance, written as one monolithic controller
// (compare footbot_diffusion_bt, the same behaviour built from the behavior repository).
//
// Every tick:
//   1. Sum the proximity readings as vectors: v = sum_i value_i (cos a_i, sin a_i).
//   2. An obstacle is ahead when |v| >= delta and v points into the front half (|angle| <= 90°).
//      Ahead within alpha of dead ahead: turn in place towards the random walk's direction;
//      otherwise turn in place away from the side it is on.
//   3. No obstacle ahead: random walk — go straight at `velocity` for t_t ticks, then turn in
//      place for t_r ticks in direction d, with t_t, t_r, d drawn uniformly from the robot's
//      random stream; repeat.
#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/math/angles.h"

namespace swarmanoid::user {

class FootBotDiffusion : public CCI_Controller {
 public:
  void Init(const ConfigNode& params) override;
  void ControlStep() override;
  void Reset() override;

 private:
  void DrawWalk();

  CCI_DifferentialSteeringActuator* wheels_ = nullptr;
  CCI_FootBotProximitySensor* proximity_ = nullptr;
  CCI_LEDsActuator* leds_ = nullptr;

  math::Radians alpha_{math::Degrees(7.5)};
  double delta_ = 0.1;
  double velocity_ = 5.0;  // cm/s
  unsigned straight_min_ = 20, straight_max_ = 100;  // ticks
  unsigned rotate_min_ = 0, rotate_max_ = 15;        // ticks

  // Random walk state.
  unsigned straight_left_ = 0, rotate_left_ = 0;  // ticks
  int direction_ = 1;                             // +1 left (counter-clockwise), -1 right
};

}  // namespace swarmanoid::user
