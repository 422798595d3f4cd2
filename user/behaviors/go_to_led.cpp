#include "user/behaviors/go_to_led.h"

#include "user/behaviors/wheels_from_vector.h"

namespace swarmanoid::behaviors {

GoToLED::GoToLED(std::string prefix, std::optional<Color> fixed_color, std::string name)
    : PrefixedBehavior(std::move(name), std::move(prefix)), fixed_color_(fixed_color) {
  if (fixed_color_) params_.color = *fixed_color_;
  SetParams(params_);
}

void GoToLED::Init(const ConfigNode& params) {
  const Params d;
  Params p;
  p.color = fixed_color_ ? *fixed_color_ : params.Get<Color>(Key("color"), d.color);
  const std::string camera = params.Get<std::string>(Key("camera"), "omnidirectional");
  if (camera == "omnidirectional")
    p.camera = Camera::kOmnidirectional;
  else if (camera == "ceiling")
    p.camera = Camera::kCeiling;
  else
    params.Fail("expected omnidirectional or ceiling, found \"" + camera + "\"", Key("camera"));
  p.speed_cm_s = params.GetInRange(Key("speed"), d.speed_cm_s, 0.0, 1000.0);
  p.filter = params.Get<bool>(Key("filter"), d.filter);
  p.alpha = ReadRecencyFactor(params, Key("alpha"), d.alpha);
  p.window = params.GetInRange<unsigned>(Key("window"), static_cast<unsigned>(d.window), 1u, 10000u);
  SetParams(p);
}

void GoToLED::SetParams(const Params& params) {
  filter_.SetAlpha(params.alpha);
  filter_.SetWindow(params.window);
  params_ = params;
  if (fixed_color_) params_.color = *fixed_color_;
}

void GoToLED::SetColor(Color color) {
  if (fixed_color_) fixed_color_ = color;
  params_.color = color;
  filter_.Reset();
}

void GoToLED::Step(CCI_FootBotState& state) {
  // Cameras start off: keep ours on (it sees from the next tick on).
  const bool omni = params_.camera == Camera::kOmnidirectional;
  if (omni)
    state.EnableOmnidirectionalCamera(true);
  else
    state.EnableCeilingCamera(true);
  const auto& blobs = omni ? state.GetOmnidirectionalCameraBlobs() : state.GetCeilingCameraBlobs();
  const ColoredBlob* closest = nullptr;
  for (const auto& blob : blobs)
    if (blob.color == params_.color && (!closest || blob.distance_m < closest->distance_m))
      closest = &blob;
  seen_ = closest != nullptr;
  if (!seen_) return;
  distance_m_ = closest->distance_m;
  direction_ = closest->angle;
  const math::Vector2 raw = math::FromPolar(distance_m_, direction_);
  const math::Radians heading = params_.filter ? math::Angle(filter_.Filter(raw)) : direction_;
  const auto wheels = WheelsSpeedFromDirection(params_.speed_cm_s, heading, WheelsMode::kNoReverse);
  state.SetWheelsVelocity(wheels.left_cm_s, wheels.right_cm_s);
}

void GoToLED::Reset() {
  filter_.Reset();
  seen_ = false;
}

std::vector<ParameterSpec> GoToLED::Parameters() const {
  const Params d;
  std::vector<ParameterSpec> specs;
  if (!fixed_color_)
    specs.push_back(Spec("color", "color", d.color.ToString(), "", "colour of the LED to go to"));
  specs.push_back(Spec("camera", "string", "omnidirectional", "",
                       "omnidirectional, or ceiling (the upward perspective camera)"));
  specs.push_back(Spec("speed", "double", DefaultText(d.speed_cm_s), "cm/s", "top wheel speed"));
  specs.push_back(Spec("filter", "bool", DefaultText(d.filter), "", "filter the blob's vector (FilterVector)"));
  specs.push_back(Spec("alpha", "double", DefaultText(d.alpha), "", "filter recency factor in the open interval (0, 1)"));
  specs.push_back(Spec("window", "unsigned", DefaultText(d.window), "ticks", "filter window"));
  return specs;
}

void GoToLED::Report(BehaviorReport& report) const {
  report.Set("blob_seen", BlobSeen());
  report.Set("blob_distance", BlobDistance());
  report.Set("blob_direction", BlobDirection().Value());
}

}  // namespace swarmanoid::behaviors
