#pragma once
// GoToLight: steer towards the strongest light-sensor reading (SetWheelsSpeedFromVector, no
// reverse, at `speed`), when it exceeds `threshold`; otherwise write nothing. Reports whether it
// saw light and at which angle.
//
// Parameters (prefix "go_to_light"): threshold (light units, [0, 1]), speed (cm/s).
#include <string>

#include "user/behaviors/footbot_behavior.h"

namespace swarmanoid::behaviors {

class GoToLight : public PrefixedBehavior {
 public:
  struct Params {
    double threshold = 0.0;    // light units in [0, 1]
    double speed_cm_s = 10.0;  // cm/s
  };

  explicit GoToLight(std::string prefix = "go_to_light");

  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  void Reset() override { seen_ = false; }
  std::vector<ParameterSpec> Parameters() const override;

  void SetParams(const Params& params) { params_ = params; }
  const Params& GetParams() const { return params_; }
  bool LightSeen() const { return seen_; }
  math::Radians LightAngle() const { return angle_; }  // robot frame, CCW from the front
  // light_seen, light_angle (rad).
  void Report(BehaviorReport& report) const override;

 private:
  Params params_;
  bool seen_ = false;
  math::Radians angle_;
};

}  // namespace swarmanoid::behaviors
