#pragma once
// epuck_diffusion_bt — diffusion for the e-puck as a behavior controller on CCI_EPuckState:
// each tick ReadState → EPuckDiffusion → ApplyState.
//
// EPuckDiffusion is a two-state machine ("diffusion": "diffuse", "avoid"). Diffusing, the robot
// goes straight at `velocity`. When its IR sensors see something ahead — their vector, the sum
// of each reading times its direction, is at least `delta` long and points within 90 degrees of
// the front — it avoids: it turns on the spot away from the obstacle (towards the side the
// vector does not point to) until the way ahead is clear. The ring LEDs are green while it
// diffuses and red while it avoids.
//
//        sensor vector ahead, >= delta                 e.g. an obstacle front-left:
//   diffuse --------------------------> avoid          vector angle > 0 -> turn right
//      ^                                   |           (left wheel forward, right back)
//      +----------- clear ahead -----------+
//
// <params velocity="5" delta="0.1"/> (cm/s, and the vector length). Defined in the header so that
// the unit tests can drive it without loading the library.
#include <cmath>
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/behavioral_toolkit/fsm.h"
#include "common/robots/epuck/ci_epuck_state.h"

namespace swarmanoid::user {

class EPuckDiffusion : public CCI_Behavior<CCI_EPuckState> {
 public:
  enum StateId { kDiffuse = 0, kAvoid = 1 };
  struct Params {
    double velocity_cm_s = 5.0;  // cm/s, at most the e-puck's 12.8
    double delta = 0.1;          // sensor vector length that counts as an obstacle
  };

  EPuckDiffusion() : CCI_Behavior("epuck_diffusion"), fsm_("diffusion") {
    fsm_.AddState(kDiffuse, "diffuse").AddTransition("obstacle", kAvoid);
    fsm_.AddState(kAvoid, "avoid").AddTransition("clear", kDiffuse);
    fsm_.SetStartState(kDiffuse);
  }

  std::vector<ParameterSpec> Parameters() const override {
    const Params d;
    return {{"velocity", "double", DefaultText(d.velocity_cm_s), "cm/s", "wheel speed"},
            {"delta", "double", DefaultText(d.delta), "", "IR vector length that counts as an obstacle"}};
  }

  void Init(const ConfigNode& params) override {
    if (!params.Valid()) return;
    params_.velocity_cm_s = params.GetInRange<double>("velocity", params_.velocity_cm_s, 0.0, 12.8);
    params_.delta = params.GetInRange<double>("delta", params_.delta, 0.0, 8.0);
  }
  void Reset() override {
    fsm_.Reset();
    turn_ = 1.0;
  }

  void Step(CCI_EPuckState& state) override {
    fsm_.Bind(state);
    // The IR sensors' vector, in the robot frame.
    double x = 0, y = 0;
    const auto& readings = state.GetProximityReadings();
    const auto& directions = CCI_EPuckProximitySensor::Directions();
    for (std::size_t i = 0; i < readings.size(); ++i) {
      x += readings[i].value * directions[i].x();
      y += readings[i].value * directions[i].y();
    }
    const bool ahead = std::hypot(x, y) >= params_.delta && std::abs(std::atan2(y, x)) <= 0.5 * math::kPi;
    if (ahead && fsm_.GetStateID() == kDiffuse) {
      // Away from the obstacle, for the whole turn: one on the left (y > 0) turns the robot right.
      turn_ = y > 0 ? -1.0 : 1.0;
      fsm_.Input("obstacle");
    } else if (!ahead && fsm_.GetStateID() == kAvoid) {
      fsm_.Input("clear");
    }
    const double v = params_.velocity_cm_s;
    if (fsm_.GetStateID() == kAvoid) {
      state.SetWheelsVelocity(-turn_ * v, turn_ * v);
      state.SetAllLEDsColor(Color::Red());
    } else {
      state.SetWheelsVelocity(v, v);
      state.SetAllLEDsColor(Color::Green());
    }
  }

  int GetStateID() const { return fsm_.GetStateID(); }

 private:
  Params params_;
  FSM fsm_;
  double turn_ = 1.0;  // while avoiding: +1 turns left (CCW), -1 right
};

class EPuckDiffusionBT : public CCI_BehaviorController<CCI_EPuckState> {
 public:
  static std::vector<ParameterSpec> DeclaredParameters() { return EPuckDiffusion().Parameters(); }

 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override { return std::make_unique<EPuckDiffusion>(); }
};

}  // namespace swarmanoid::user
