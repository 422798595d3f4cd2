#pragma once
// eyebot_mark_waypoint_controller — an eye-bot that marks a place from the ceiling.
//
//   fly ----(within tolerance of the waypoint for settle_ticks ticks)----> attach
//   attach --(hanging from the ceiling)--> mark: the bottom light on
//   (attach="false": fly --> mark, hovering at the waypoint)
//
// The eye-bot flies to its waypoint (the base's centre, m, arena frame) with the flight
// actuator's position mode, knowing where it is from its positioning sensor; then it turns its
// magnet on (it rises straight up and hangs from the ceiling) and lights its bottom RGB light,
// which foot-bots below see with their ceiling cameras.
//
// <params> waypoints="x,y,z;..." light_colors="green;..." (robot k takes item k of each list,
// k the number its id ends with), tolerance (m, 0.05), settle_ticks (3), attach (true).
// Devices: eyebot_flight, eyebot_ceiling_attachment (actuator and sensor), eyebot_rgb_light,
// positioning.
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/robots/eyebot/ci_eyebot_state.h"

namespace swarmanoid::user {

class MarkWaypoint : public CCI_Behavior<CCI_EyeBotState> {
 public:
  enum class Phase { kFly, kAttach, kMark };
  MarkWaypoint() : CCI_Behavior("mark_waypoint") {}

  void Init(const ConfigNode& params) override;
  void Step(CCI_EyeBotState& state) override;
  std::vector<ParameterSpec> Parameters() const override;

  Phase GetPhase() const { return phase_; }
  const math::Vector3& Waypoint() const { return waypoint_; }

 private:
  void Enter(CCI_EyeBotState& state, Phase next, const char* label);

  std::vector<math::Vector3> waypoints_;
  std::vector<Color> colors_;
  bool chosen_ = false;
  math::Vector3 waypoint_ = math::Vector3::Zero();
  Color light_ = Color::Green();
  double tolerance_m_ = 0.05;
  unsigned settle_ticks_ = 3;
  bool attach_ = true;
  Phase phase_ = Phase::kFly;
  unsigned settled_ = 0;
};

class EyeBotMarkWaypointController : public CCI_BehaviorController<CCI_EyeBotState> {
 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<MarkWaypoint>();
  }
};

}  // namespace swarmanoid::user
