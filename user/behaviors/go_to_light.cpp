#include "user/behaviors/go_to_light.h"

#include "user/behaviors/wheels_from_vector.h"

namespace swarmanoid::behaviors {

GoToLight::GoToLight(std::string prefix) : PrefixedBehavior("go_to_light", std::move(prefix)) {}

void GoToLight::Init(const ConfigNode& params) {
  const Params d;
  params_.threshold = params.GetInRange(Key("threshold"), d.threshold, 0.0, 1.0);
  params_.speed_cm_s = params.GetInRange(Key("speed"), d.speed_cm_s, 0.0, 1000.0);
}

void GoToLight::Step(CCI_FootBotState& state) {
  const auto& readings = state.GetLightReadings();
  std::size_t strongest = 0;
  for (std::size_t i = 1; i < readings.size(); ++i)
    if (readings[i].value > readings[strongest].value) strongest = i;
  seen_ = readings[strongest].value > params_.threshold;
  if (!seen_) return;
  angle_ = readings[strongest].angle;
  const auto wheels = WheelsSpeedFromDirection(params_.speed_cm_s, angle_, WheelsMode::kNoReverse);
  state.SetWheelsVelocity(wheels.left_cm_s, wheels.right_cm_s);
}

std::vector<ParameterSpec> GoToLight::Parameters() const {
  const Params d;
  return {
      Spec("threshold", "double", DefaultText(d.threshold), "", "reading above which light is seen, in [0, 1]"),
      Spec("speed", "double", DefaultText(d.speed_cm_s), "cm/s", "top wheel speed"),
  };
}

void GoToLight::Report(BehaviorReport& report) const {
  report.Set("light_seen", LightSeen());
  report.Set("light_angle", LightAngle().Value());
}

}  // namespace swarmanoid::behaviors
