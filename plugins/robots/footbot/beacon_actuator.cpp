// footbot_beacon:default — the RGB beacon on top of the foot-bot (0.3 m above the base): its
// colour goes into the robot's SingleLEDPart, which the LED media show to cameras looking from
// above (eye-bots). Black is off. No noise: it moves nothing.
#include "common/robots/footbot/ci_footbot_beacon_actuator.h"
#include "plugins/robots/footbot/footbot_parts.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::footbot {
namespace {

class BeaconActuator final : public CCI_FootBotBeaconActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation&, const ConfigNode&) override {
    beacon_ = &RequirePart<sim::SingleLEDPart>(robot, "beacon");
    color_ = beacon_->color;
  }
  void Update() override { beacon_->color = color_; }
  CCI_Actuator& Interface() override { return *this; }

 private:
  sim::SingleLEDPart* beacon_ = nullptr;
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::footbot::BeaconActuator,
                             {.name = "footbot_beacon:default",
                              .short_description = "Sets the colour of the RGB beacon on top (black = off)",
                              .author = "swarmanoid",
                              .robots = {"foot-bot"}})
