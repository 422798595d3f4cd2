#include "user/behaviors/random_walk.h"

#include <limits>

namespace swarmanoid::behaviors {

RandomWalk::RandomWalk(std::string prefix) : PrefixedBehavior("random_walk", std::move(prefix)) {}

void RandomWalk::Init(const ConfigNode& params) {
  const Params d;
  constexpr double kMaxSpeed = 1000.0;  // cm/s: a bound against typos, far above any robot
  constexpr std::uint64_t kMaxTicks = std::numeric_limits<std::uint32_t>::max();
  Params p;
  p.min_speed_cm_s = params.GetInRange(Key("min_speed"), d.min_speed_cm_s, 0.0, kMaxSpeed);
  p.max_speed_cm_s = params.GetInRange(Key("max_speed"), d.max_speed_cm_s, 0.0, kMaxSpeed);
  p.min_rotation_ticks = params.GetInRange<std::uint64_t>(Key("min_rotation_ticks"), d.min_rotation_ticks, 0, kMaxTicks);
  p.max_rotation_ticks = params.GetInRange<std::uint64_t>(Key("max_rotation_ticks"), d.max_rotation_ticks, 0, kMaxTicks);
  p.min_straight_ticks = params.GetInRange<std::uint64_t>(Key("min_straight_ticks"), d.min_straight_ticks, 1, kMaxTicks);
  p.max_straight_ticks = params.GetInRange<std::uint64_t>(Key("max_straight_ticks"), d.max_straight_ticks, 1, kMaxTicks);
  p.rotation_speed_cm_s = params.GetInRange(Key("rotation_speed"), d.rotation_speed_cm_s, 0.0, kMaxSpeed);
  // Intervals are checked here too, so the error can point at the element.
  if (p.min_speed_cm_s > p.max_speed_cm_s) params.Fail("min_speed > max_speed", Key("min_speed"));
  if (p.min_rotation_ticks > p.max_rotation_ticks)
    params.Fail("min_rotation_ticks > max_rotation_ticks", Key("min_rotation_ticks"));
  if (p.min_straight_ticks > p.max_straight_ticks)
    params.Fail("min_straight_ticks > max_straight_ticks", Key("min_straight_ticks"));
  SetParams(p);
}

void RandomWalk::SetParams(const Params& p) {
  if (p.min_speed_cm_s < 0 || p.min_speed_cm_s > p.max_speed_cm_s || p.rotation_speed_cm_s < 0)
    throw InputError("random walk: speeds must satisfy 0 <= min_speed <= max_speed");
  if (p.min_rotation_ticks > p.max_rotation_ticks || p.min_straight_ticks > p.max_straight_ticks)
    throw InputError("random walk: tick intervals must satisfy min <= max");
  // A phase pair of zero ticks would draw again at once, forever.
  if (p.min_straight_ticks == 0)
    throw InputError("random walk: min_straight_ticks must be at least 1");
  params_ = p;
  Reset();
}

void RandomWalk::Step(CCI_FootBotState& state) {
  if (rotation_left_ == 0 && straight_left_ == 0) {
    RandomStream& random = state.Random();
    draw_.speed_cm_s = random.Uniform(params_.min_speed_cm_s, params_.max_speed_cm_s);
    draw_.rotation_ticks = static_cast<std::uint64_t>(
        random.UniformInt(static_cast<std::int64_t>(params_.min_rotation_ticks),
                          static_cast<std::int64_t>(params_.max_rotation_ticks)));
    draw_.straight_ticks = static_cast<std::uint64_t>(
        random.UniformInt(static_cast<std::int64_t>(params_.min_straight_ticks),
                          static_cast<std::int64_t>(params_.max_straight_ticks)));
    draw_.direction = random.Bernoulli(0.5) ? 1 : -1;
    rotation_left_ = draw_.rotation_ticks;
    straight_left_ = draw_.straight_ticks;
  }
  if (rotation_left_ > 0) {
    --rotation_left_;
    const double w = params_.rotation_speed_cm_s * draw_.direction;
    state.SetWheelsVelocity(-w, w);
  } else {
    --straight_left_;
    state.SetWheelsVelocity(draw_.speed_cm_s, draw_.speed_cm_s);
  }
}

void RandomWalk::Reset() {
  rotation_left_ = straight_left_ = 0;
  draw_ = Draw{};
}

std::vector<ParameterSpec> RandomWalk::Parameters() const {
  const Params d;
  return {
      Spec("min_speed", "double", DefaultText(d.min_speed_cm_s), "cm/s", "lowest straight-phase speed"),
      Spec("max_speed", "double", DefaultText(d.max_speed_cm_s), "cm/s", "highest straight-phase speed (excluded)"),
      Spec("min_rotation_ticks", "uint64", DefaultText(d.min_rotation_ticks), "ticks", "shortest rotation"),
      Spec("max_rotation_ticks", "uint64", DefaultText(d.max_rotation_ticks), "ticks", "longest rotation"),
      Spec("min_straight_ticks", "uint64", DefaultText(d.min_straight_ticks), "ticks", "shortest straight run (>= 1)"),
      Spec("max_straight_ticks", "uint64", DefaultText(d.max_straight_ticks), "ticks", "longest straight run"),
      Spec("rotation_speed", "double", DefaultText(d.rotation_speed_cm_s), "cm/s", "wheel speed while rotating in place"),
  };
}

void RandomWalk::Report(BehaviorReport& report) const {
  report.Set("phase", std::string(CurrentPhase() == Phase::kRotating ? "rotating" : "straight"));
  report.Set("speed", draw_.speed_cm_s);
  report.Set("rotation_ticks", static_cast<std::int64_t>(draw_.rotation_ticks));
  report.Set("straight_ticks", static_cast<std::int64_t>(draw_.straight_ticks));
  report.Set("direction", static_cast<std::int64_t>(draw_.direction));
}

}  // namespace swarmanoid::behaviors
