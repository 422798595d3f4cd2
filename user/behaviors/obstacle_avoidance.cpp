#include "user/behaviors/obstacle_avoidance.h"

#include <cmath>

#include "user/behaviors/wheels_from_vector.h"

namespace swarmanoid::behaviors {

ObstacleAvoidance::ObstacleAvoidance(std::string prefix)
    : PrefixedBehavior("obstacle_avoidance", std::move(prefix)) {
  SetParams(params_);
}

void ObstacleAvoidance::Init(const ConfigNode& params) {
  const Params d;
  Params p;
  const std::string method = params.Get<std::string>(Key("method"), "vector");
  if (method == "dummy")
    p.method = Method::kDummy;
  else if (method == "vector")
    p.method = Method::kVector;
  else
    params.Fail("expected dummy or vector, found \"" + method + "\"", Key("method"));
  p.threshold = params.GetInRange(Key("threshold"), d.threshold, 0.0, 24.0);
  p.speed_cm_s = params.GetInRange(Key("speed"), d.speed_cm_s, 0.0, 1000.0);
  p.alpha = ReadRecencyFactor(params, Key("alpha"), d.alpha);
  p.window = params.GetInRange<unsigned>(Key("window"), static_cast<unsigned>(d.window), 1u, 10000u);
  constexpr double kDegree = math::kPi / 180.0;
  p.activation_centre = math::Radians(params.GetInRange(Key("activation_centre"), 0.0, -360.0, 360.0) * kDegree);
  p.activation_half_angle =
      math::Radians(params.GetInRange(Key("activation_half_angle"), 180.0, 0.0, 180.0) * kDegree);
  SetParams(p);
}

void ObstacleAvoidance::SetActivationArea(math::Radians centre, math::Radians half_angle) {
  params_.activation_centre = centre;
  params_.activation_half_angle = half_angle;
}

bool ObstacleAvoidance::Considers(math::Radians angle) const {
  if (params_.activation_half_angle.Value() >= math::kPi) return true;
  return std::abs(math::AngleDifference(angle, params_.activation_centre).Value()) <=
         params_.activation_half_angle.Value();
}

void ObstacleAvoidance::SetParams(const Params& params) {
  filter_.SetAlpha(params.alpha);
  filter_.SetWindow(params.window);
  params_ = params;
}

void ObstacleAvoidance::Step(CCI_FootBotState& state) {
  seen_ = false;
  if (params_.method == Method::kDummy)
    StepDummy(state);
  else
    StepVector(state);
}

void ObstacleAvoidance::StepDummy(CCI_FootBotState& state) {
  const auto& readings = state.GetProximityReadings();
  std::size_t strongest = readings.size();
  for (std::size_t i = 0; i < readings.size(); ++i)
    if (Considers(readings[i].angle) && (strongest == readings.size() || readings[i].value > readings[strongest].value))
      strongest = i;
  if (strongest == readings.size() || !(readings[strongest].value > params_.threshold)) return;
  seen_ = true;
  angle_ = readings[strongest].angle;
  // Away from the obstacle: right (clockwise) when it is on the left.
  const double s = params_.speed_cm_s;
  if (angle_.Value() > 0)
    state.SetWheelsVelocity(s, -s);
  else
    state.SetWheelsVelocity(-s, s);
}

void ObstacleAvoidance::StepVector(CCI_FootBotState& state) {
  // The ring's directions are fixed: no trigonometry per tick. Plain doubles keep the sum in
  // registers.
  const auto& readings = state.GetProximityReadings();
  const auto& directions = CCI_FootBotProximitySensor::Directions();
  double x = 0.0, y = 0.0;
  const bool whole_ring = params_.activation_half_angle.Value() >= math::kPi;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    if (!whole_ring && !Considers(readings[i].angle)) continue;
    x += readings[i].value * directions[i].x();
    y += readings[i].value * directions[i].y();
  }
  const math::Vector2 filtered = filter_.Filter(math::Vector2(x, y));
  // Squared lengths: no square root on the common, obstacle-free path.
  if (!(filtered.squaredNorm() > params_.threshold * params_.threshold)) return;
  seen_ = true;
  angle_ = math::Angle(filtered);
  // Opposite of angle_ (in (-pi, pi]) without a general normalisation.
  double away = angle_.Value() + math::kPi;
  if (away > math::kPi) away -= math::kTwoPi;
  const auto wheels =
      WheelsSpeedFromDirection(params_.speed_cm_s, math::Radians(away), WheelsMode::kNoReverse);
  state.SetWheelsVelocity(wheels.left_cm_s, wheels.right_cm_s);
}

void ObstacleAvoidance::Reset() {
  filter_.Reset();
  seen_ = false;
}

std::vector<ParameterSpec> ObstacleAvoidance::Parameters() const {
  const Params d;
  return {
      Spec("method", "string", "vector", "", "dummy (turn from the strongest reading) or vector"),
      Spec("threshold", "double", DefaultText(d.threshold), "", "reading (dummy) or filtered sum length (vector) above which an obstacle is seen"),
      Spec("speed", "double", DefaultText(d.speed_cm_s), "cm/s", "wheel speed while avoiding"),
      Spec("alpha", "double", DefaultText(d.alpha), "", "vector filter recency factor in the open interval (0, 1)"),
      Spec("window", "unsigned", DefaultText(d.window), "ticks", "vector filter window"),
      Spec("activation_centre", "double", "0", "degrees", "centre of the activation area (robot frame, CCW from the front)"),
      Spec("activation_half_angle", "double", "180", "degrees",
           "readings within this angle of the centre are considered (180: the whole ring)"),
  };
}

void ObstacleAvoidance::Report(BehaviorReport& report) const {
  report.Set("obstacle_seen", ObstacleSeen());
  report.Set("obstacle_angle", ObstacleAngle().Value());
}

}  // namespace swarmanoid::behaviors
