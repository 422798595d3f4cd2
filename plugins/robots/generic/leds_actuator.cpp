// leds:default — copies the commanded colours onto the robot's LED ring.
#include "common/control_interface/ci_leds_actuator.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins {
namespace {

class LEDsActuator final : public CCI_LEDsActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation&, const ConfigNode&) override {
    ring_ = robot.leds.get();
    if (!ring_) throw InputError("the " + robot.Type() + " has no LEDs");
    Resize(ring_->leds.size());
    for (std::size_t i = 0; i < ring_->leds.size(); ++i) colors_[i] = ring_->leds[i].color;
  }
  void Update() override {
    for (std::size_t i = 0; i < colors_.size(); ++i) ring_->leds[i].color = colors_[i];
  }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::LEDRingPart* ring_ = nullptr;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::LEDsActuator,
                             {.name = "leds:default",
                              .short_description = "Sets the colours of the robot's LED ring",
                              .author = "swarmanoid"})
