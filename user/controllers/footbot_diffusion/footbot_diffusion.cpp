#include "user/controllers/footbot_diffusion/footbot_diffusion.h"

#include <cmath>

namespace swarmanoid::user {

void FootBotDiffusion::Init(const ConfigNode& params) {
  wheels_ = &GetActuator<CCI_DifferentialSteeringActuator>("differential_steering");
  proximity_ = &GetSensor<CCI_FootBotProximitySensor>("footbot_proximity");
  if (HasActuator("leds")) leds_ = &GetActuator<CCI_LEDsActuator>("leds");
  if (params.Valid()) {
    alpha_ = math::Radians(params.Get<math::Degrees>("alpha", math::Degrees(7.5)));
    delta_ = params.GetInRange<double>("delta", 0.1, 0.0, 24.0);
    velocity_ = params.GetInRange<double>("velocity", 5.0, 0.0, 1000.0);
    straight_min_ = params.Get<unsigned>("straight_ticks_min", 20);
    straight_max_ = params.Get<unsigned>("straight_ticks_max", 100);
    rotate_min_ = params.Get<unsigned>("rotate_ticks_min", 0);
    rotate_max_ = params.Get<unsigned>("rotate_ticks_max", 15);
    if (straight_min_ > straight_max_) params.Fail("expected straight_ticks_min <= straight_ticks_max", "straight_ticks_min");
    if (rotate_min_ > rotate_max_) params.Fail("expected rotate_ticks_min <= rotate_ticks_max", "rotate_ticks_min");
  }
  Reset();
}

void FootBotDiffusion::Reset() {
  straight_left_ = rotate_left_ = 0;
  direction_ = 1;
  if (leds_) leds_->SetAllColors(Color::Black());
}

void FootBotDiffusion::DrawWalk() {
  straight_left_ = static_cast<unsigned>(Random().UniformInt(straight_min_, straight_max_));
  rotate_left_ = static_cast<unsigned>(Random().UniformInt(rotate_min_, rotate_max_));
  direction_ = Random().Bernoulli(0.5) ? 1 : -1;
}

void FootBotDiffusion::ControlStep() {
  double x = 0, y = 0;
  const auto& readings = proximity_->GetReadings();
  const auto& directions = CCI_FootBotProximitySensor::Directions();
  for (std::size_t i = 0; i < readings.size(); ++i) {
    x += readings[i].value * directions[i].x();
    y += readings[i].value * directions[i].y();
  }
  const double length = std::hypot(x, y);
  const double angle = std::atan2(y, x);
  if (length >= delta_ && std::abs(angle) <= 0.5 * math::kPi) {
    // Obstacle ahead: turn in place.
    const int turn = std::abs(angle) <= alpha_.Value() ? direction_ : (angle > 0 ? -1 : 1);
    wheels_->SetLinearVelocity(-turn * velocity_, turn * velocity_);
    if (leds_) leds_->SetAllColors(Color::Red());
    return;
  }
  if (leds_) leds_->SetAllColors(Color::Green());
  if (straight_left_ == 0 && rotate_left_ == 0) DrawWalk();
  if (straight_left_ > 0) {
    --straight_left_;
    wheels_->SetLinearVelocity(velocity_, velocity_);
  } else {
    --rotate_left_;
    wheels_->SetLinearVelocity(-direction_ * velocity_, direction_ * velocity_);
  }
}

}  // namespace swarmanoid::user

SWARMANOID_REGISTER_CONTROLLER(swarmanoid::user::FootBotDiffusion,
                               {.name = "footbot_diffusion_controller",
                                .short_description = "Random walk with obstacle avoidance (monolithic)",
                                .author = "swarmanoid",
                                .parameters = {
                                    {"alpha", "degrees", "7.5", "deg", "half-width of the dead-ahead cone"},
                                    {"delta", "double", "0.1", "", "proximity vector length that counts as an obstacle"},
                                    {"velocity", "double", "5", "cm/s", "wheel speed"},
                                    {"straight_ticks_min", "int", "20", "ticks", "shortest straight leg"},
                                    {"straight_ticks_max", "int", "100", "ticks", "longest straight leg"},
                                    {"rotate_ticks_min", "int", "0", "ticks", "shortest turn"},
                                    {"rotate_ticks_max", "int", "15", "ticks", "longest turn"}}})
