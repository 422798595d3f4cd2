#pragma once
// WarnObstacle, the example of docs/behaviors.md: the LEDs red while an obstacle is close, off
// otherwise. It writes the LEDs in both cases: LEDs that no behavior sets keep their colour.
// Composed after RandomWalk and ObstacleAvoidance in warn_obstacle_controller.cpp.
#include "user/behaviors/footbot_behavior.h"

namespace swarmanoid::user {

class WarnObstacle : public behaviors::PrefixedBehavior {
 public:
  WarnObstacle() : PrefixedBehavior("warn_obstacle", "warn_obstacle") {}
  void Init(const ConfigNode& params) override {
    threshold_ = params.GetInRange(Key("threshold"), 0.05, 0.0, 1.0);  // warn_obstacle_threshold
  }
  void Step(CCI_FootBotState& state) override {
    bool close = false;
    for (const auto& r : state.GetProximityReadings()) close = close || r.value > threshold_;
    state.SetAllLEDsColor(close ? Color::Red() : Color::Black());
  }
  std::vector<ParameterSpec> Parameters() const override {
    return {Spec("threshold", "double", "0.05", "", "reading above which the LEDs turn red")};
  }

 private:
  double threshold_ = 0.05;
};

}  // namespace swarmanoid::user
