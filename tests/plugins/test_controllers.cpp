// Controllers for the tests.
//   test_wheels_controller: constant wheel speeds (params left, right in cm/s), LEDs from `color`.
//   test_throwing_controller: throws from ControlStep at tick `throw_at` (or from Init when
//                             throw_at = 0).
//   test_chatty_controller: logs "step N" every tick and flips an FSM "mood" between calm and
//                           busy every two ticks (from calm to busy at ticks 2, 6, 10...).
//   test_moody_controller: a foot-bot behavior controller whose behavior "mood" starts calm and
//                          turns busy at tick `busy_at` (3).
#include <new>
#include <stdexcept>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/logging/log.h"
#include "common/robots/footbot/ci_footbot_state.h"

namespace {

using namespace swarmanoid;

class WheelsController : public CCI_Controller {
 public:
  void Init(const ConfigNode& params) override {
    wheels_ = &GetActuator<CCI_DifferentialSteeringActuator>("differential_steering");
    left_ = params.Get<double>("left", 0.0);
    right_ = params.Get<double>("right", 0.0);
    if (HasActuator("leds")) {
      leds_ = &GetActuator<CCI_LEDsActuator>("leds");
      color_ = params.Get<Color>("color", Color::Black());
    }
  }
  void ControlStep() override {
    wheels_->SetLinearVelocity(left_, right_);
    if (leds_) leds_->SetAllColors(color_);
  }

 private:
  CCI_DifferentialSteeringActuator* wheels_ = nullptr;
  CCI_LEDsActuator* leds_ = nullptr;
  double left_ = 0, right_ = 0;
  Color color_;
};

class ThrowingController : public CCI_Controller {
 public:
  void Init(const ConfigNode& params) override {
    throw_at_ = params.Get<std::uint64_t>("throw_at", 5);
    bad_alloc_ = params.Get<std::string>("what", "error") == "bad_alloc";
    if (throw_at_ == 0) throw std::runtime_error("cannot initialise (on purpose)");
  }
  void ControlStep() override {
    if (Tick() != throw_at_) return;
    if (bad_alloc_) throw std::bad_alloc();
    throw std::out_of_range("boom at tick " + std::to_string(Tick()));
  }

 private:
  std::uint64_t throw_at_ = 5;
  bool bad_alloc_ = false;  // what="bad_alloc": an allocation that fails
};

class ChattyController : public CCI_Controller {
 public:
  void Init(const ConfigNode&) override {}
  void ControlStep() override {
    LogInfo() << "step " << Tick();
    if (Tick() % 2 != 0) return;
    const bool to_busy = Tick() % 4 == 2;
    StateChanges().push_back({Tick(), "mood", to_busy ? "calm" : "busy", to_busy ? "busy" : "calm", "flip"});
  }
};

class Mood : public CCI_Behavior<CCI_FootBotState> {
 public:
  Mood() : CCI_Behavior("mood") {
    AddState(0, "calm").AddTransition("tired", 1);
    AddState(1, "busy");
    SetStartState(0);
  }
  void Init(const ConfigNode& params) override { busy_at_ = params.Get<std::uint64_t>("busy_at", 3); }
  void Step(CCI_FootBotState& state) override {
    Bind(state);
    if (state.Tick() >= busy_at_) Input("tired");
  }
  std::vector<ParameterSpec> Parameters() const override { return {{"busy_at", "int", "3", "ticks", ""}}; }

 private:
  std::uint64_t busy_at_ = 3;
};

class MoodyController : public CCI_BehaviorController<CCI_FootBotState> {
 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override { return std::make_unique<Mood>(); }
};

}  // namespace

SWARMANOID_REGISTER_CONTROLLER(MoodyController,
                               {.name = "test_moody_controller",
                                .short_description = "Test: a behavior \"mood\", calm, then busy from tick busy_at",
                                .parameters = {{"busy_at", "int", "3", "ticks", ""}}})
SWARMANOID_REGISTER_CONTROLLER(ChattyController,
                               {.name = "test_chatty_controller",
                                .short_description = "Test: logs every tick, flips an FSM every two"})
SWARMANOID_REGISTER_CONTROLLER(WheelsController,
                               {.name = "test_wheels_controller",
                                .short_description = "Test: constant wheel speeds",
                                .parameters = {{"left", "double", "0", "cm/s", ""},
                                               {"right", "double", "0", "cm/s", ""},
                                               {"color", "color", "black", "", ""}}})
SWARMANOID_REGISTER_CONTROLLER(ThrowingController,
                               {.name = "test_throwing_controller",
                                .short_description = "Test: throws at a given tick",
                                .parameters = {{"throw_at", "int", "5", "ticks", "0 = throw from Init"},
                                               {"what", "string", "error", "", "error, or bad_alloc (std::bad_alloc)"}}})
