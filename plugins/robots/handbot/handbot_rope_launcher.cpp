// handbot_rope_launcher:default (actuator and sensor) — the magnet on a rope.
//
//   ceiling (ferro-magnetic) ===========M===========     M: the magnet, attached
//                                       |
//                                       | rope: length = ceiling - top of the hand-bot
//                                     [hand-bot]         climbs when wound, descends when let out
//   floor ______________________________________
//
// The actuator runs the launcher's state machine (see ci_handbot_rope_launcher_actuator.h):
// a launch sends the magnet up at `launch_speed`; when it reaches the ceiling (the arena's top)
// within `max_length` it attaches, otherwise it falls back and rewinds. Attached, Wind(speed)
// sets the winch (at most `max_winding_speed`, pulling at most `max_force`), and the engine
// that owns the hand-bot (ode) hangs it from the rope (TetherPart) and moves it. Release lets
// the magnet go (the hand-bot falls if it hangs) and rewinds the rope at `rewind_speed`.
//
// The sensor reports the state, the rope's length and how much the hand-bot has climbed since
// the magnet caught (with optional Gaussian noise, m, on both lengths).
#include <algorithm>

#include "common/robots/handbot/ci_handbot_rope_launcher_actuator.h"
#include "plugins/robots/handbot/handbot_entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::handbot {
namespace {

class RopeLauncherActuator final : public CCI_HandBotRopeLauncherActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    rope_ = &RequirePart<RopePart>(robot, "handbot_rope_launcher");
    tether_ = &RequirePart<sim::TetherPart>(robot, "handbot_rope_launcher");
    dt_ = simulation.TickLength();
    launch_speed_ = xml.GetPositive("launch_speed", 2.0);
    max_length_ = xml.GetPositive("max_length", 4.0);
    max_winding_speed_ = xml.GetPositive("max_winding_speed", 0.1);
    rewind_speed_ = xml.GetPositive("rewind_speed", 1.0);
    tether_->max_force_n = xml.GetPositive("max_force", 60.0);
  }

  void Update() override {
    using State = RopePart::State;
    RopePart& r = *rope_;
    sim::TetherPart& t = *tether_;
    const double gap = space_->CeilingZ() - LauncherHeight(robot_->body);  // launcher to ceiling
    switch (r.state) {
      case State::kRewound:
        r.length_m = 0.0;
        if (command_ == Command::kLaunch) r.state = State::kLaunching;
        break;
      case State::kLaunching:
        r.length_m += launch_speed_ * dt_;
        if (r.length_m >= gap && gap <= max_length_) {
          // The magnet catches the ceiling above the launcher.
          r.state = State::kAttached;
          r.length_m = r.length_at_attach_m = gap;
          t.attached = true;
          t.anchor_m = robot_->body.position.head<2>();
          t.winding_speed_m_s = 0.0;
        } else if (r.length_m >= max_length_) {
          r.state = State::kRewinding;  // nothing within reach: it falls back
        }
        break;
      case State::kAttached:
        r.length_m = std::max(0.0, gap);
        if (command_ == Command::kRelease) {
          t.attached = false;
          t.winding_speed_m_s = 0.0;
          r.state = State::kRewinding;
        } else {
          t.winding_speed_m_s =
              command_ == Command::kWind ? std::clamp(speed_m_s_, -max_winding_speed_, max_winding_speed_) : 0.0;
        }
        break;
      case State::kRewinding:
        t.attached = false;
        r.length_m = std::max(0.0, r.length_m - rewind_speed_ * dt_);
        if (r.length_m == 0.0) r.state = State::kRewound;
        break;
    }
  }
  void Reset() override { CCI_HandBotRopeLauncherActuator::Reset(); }
  CCI_Actuator& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  RopePart* rope_ = nullptr;
  sim::TetherPart* tether_ = nullptr;
  double dt_ = 0.1;
  double launch_speed_ = 2.0, max_length_ = 4.0, max_winding_speed_ = 0.1, rewind_speed_ = 1.0;
};

class RopeLauncherSensor final : public CCI_HandBotRopeLauncherSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    rope_ = &RequirePart<RopePart>(robot, "handbot_rope_launcher");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/handbot_rope_launcher");
  }
  void Update() override {
    using State = RopePart::State;
    const RopePart& r = *rope_;
    static constexpr CCI_HandBotRopeLauncherSensor::State kStates[] = {
        CCI_HandBotRopeLauncherSensor::State::kRewound, CCI_HandBotRopeLauncherSensor::State::kLaunching,
        CCI_HandBotRopeLauncherSensor::State::kAttached, CCI_HandBotRopeLauncherSensor::State::kRewinding};
    reading_.state = kStates[static_cast<int>(r.state)];
    double length = r.length_m;
    // Attached, the rope is as long as the gap between the launcher and the ceiling now.
    if (r.state == State::kAttached) length = std::max(0.0, space_->CeilingZ() - LauncherHeight(robot_->body));
    double climbed = r.state == State::kAttached ? r.length_at_attach_m - length : 0.0;
    if (noise_std_dev_ > 0) {
      const double n = random_.Gaussian(0, noise_std_dev_);
      length = std::max(0.0, length + n);
      if (r.state == State::kAttached) climbed -= n;
    }
    reading_.rope_length_m = length;
    reading_.climbed_m = climbed;
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  const RopePart* rope_ = nullptr;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins::handbot

SWARMANOID_REGISTER_ACTUATOR(
    swarmanoid::plugins::handbot::RopeLauncherActuator,
    {.name = "handbot_rope_launcher:default",
     .short_description = "Launches the magnet to the ceiling, winds the rope to climb or descend, releases",
     .long_description = "The hand-bot climbs only in an engine that simulates its rope (ode); elsewhere the rope "
                         "attaches but does not lift it.",
     .author = "swarmanoid",
     .parameters = {{"launch_speed", "double", "2", "m/s", "speed of the magnet going up"},
                    {"max_length", "double", "4", "m", "length of the rope"},
                    {"max_winding_speed", "double", "0.1", "m/s", "fastest climb or descent"},
                    {"max_force", "double", "60", "N", "the most the winch pulls"},
                    {"rewind_speed", "double", "1", "m/s", "speed of the rope rewinding after a release"}},
     .robots = {"hand-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::handbot::RopeLauncherSensor,
                           {.name = "handbot_rope_launcher:default",
                            .short_description = "The rope launcher's state, the rope's length, the height climbed",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "m", "Gaussian noise on the lengths"}},
                            .robots = {"hand-bot"}})
