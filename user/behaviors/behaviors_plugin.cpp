// The behavior repository as a plugin library: every behavior and utility of user/behaviors/,
// registered by name with its declared parameters. Built into libswarmanoid_behaviors.so (a
// core plugin, loaded at start) and linked into robot executables; the behaviors' own code is the
// static library swarmanoid_behaviors, which controllers also link to use the classes directly.
//
// Behaviors (the root_behavior of a behavior controller, behavior(name) in Lua), with the
// parameters each declares (CCI_Behavior::Parameters, prefixed by its name unless said):
//   foot-bot   random_walk, obstacle_avoidance, go_to_led, go_to_light, random_walk_avoidance,
//              follow_led_chain, phatbot_follow_chain, assemble, push, pull (prefix phatbot), assemble_and_move
//   hand-bot   handbot_slots, handbot_push_cue
// Utilities (utility.<name> in Lua): wheels_from_direction, wheels_from_vector, proximity_angle,
// filter_vector.
#include <algorithm>
#include <memory>

#include "common/behavioral_toolkit/ci_behavior_registry.h"
#include "common/behavioral_toolkit/ci_utility.h"
#include "user/behaviors/assemble.h"
#include "user/behaviors/assemble_and_move.h"
#include "user/behaviors/filter_vector.h"
#include "user/behaviors/follow_led_chain.h"
#include "user/behaviors/phatbot_follow_chain.h"
#include "user/behaviors/go_to_led.h"
#include "user/behaviors/go_to_light.h"
#include "user/behaviors/handbot_push_cue.h"
#include "user/behaviors/handbot_slots.h"
#include "user/behaviors/obstacle_avoidance.h"
#include "user/behaviors/proximity_angle.h"
#include "user/behaviors/push_pull.h"
#include "user/behaviors/random_walk.h"
#include "user/behaviors/random_walk_avoidance.h"
#include "user/behaviors/wheels_from_vector.h"

namespace swarmanoid::behaviors {
namespace {

// --- Utilities -------------------------------------------------------------------------------

WheelsMode ModeOf(const std::string& mode) {
  if (mode == "no_reverse") return WheelsMode::kNoReverse;
  if (mode == "with_reverse") return WheelsMode::kWithReverse;
  if (mode == "reverse_only") return WheelsMode::kReverseOnly;
  throw InputError("mode: expected \"no_reverse\", \"with_reverse\" or \"reverse_only\", found \"" + mode + "\"");
}

const ParameterSpec kModeSpec = {"mode", "string", "no_reverse", "",
                                 "no_reverse, with_reverse (a target behind is approached rear first) or reverse_only"};

// wheels_from_direction(speed, direction [, mode]) -> left, right (cm/s)
class WheelsFromDirection final : public CCI_Utility {
 public:
  Values Call(const Values& a) override {
    const auto w = WheelsSpeedFromDirection(Number(a, 0), math::Radians(Number(a, 1)), ModeOf(Text(a, 2)));
    return {w.left_cm_s, w.right_cm_s};
  }
};

// wheels_from_vector(x, y, max_speed [, mode]) -> left, right (cm/s)
class WheelsFromVector final : public CCI_Utility {
 public:
  Values Call(const Values& a) override {
    const auto w = WheelsSpeedFromVector(math::Vector2(Number(a, 0), Number(a, 1)), Number(a, 2), ModeOf(Text(a, 3)));
    return {w.left_cm_s, w.right_cm_s};
  }
};

// proximity_angle(index, count) -> rad
class ProximityAngle final : public CCI_Utility {
 public:
  Values Call(const Values& a) override {
    const std::int64_t index = Integer(a, 0), count = Integer(a, 1);
    if (count < 1) throw InputError("count: a ring has at least one sensor, found " + std::to_string(count));
    if (index < 0 || index >= count) throw InputError("index: the ring has " + std::to_string(count) + " sensors");
    return {GetProximityAngle(static_cast<std::size_t>(index), static_cast<std::size_t>(count)).Value()};
  }
};

// filter_vector(alpha, window) -> an object: filter(x, y) -> x, y; reset(); set_alpha(a); set_window(w)
class FilterVectorUtility final : public CCI_Utility {
 public:
  static constexpr std::int64_t kMaxWindow = 100000;  // ticks

  Values Call(const Values& a) override {
    filter_ = FilterVector(Alpha(Number(a, 0)), Window(Integer(a, 1)));
    return {};
  }
  std::vector<Method> Methods() const override {
    return {{"filter", {{"x", "double", "", "", "the input"}, {"y", "double", "", "", ""}}, "-> the filtered x, y"},
            {"reset", {}, "forgets every input"},
            {"set_alpha", {{"alpha", "double", "", "", "in (0, 1)"}}, "the weight of the newest input"},
            {"set_window", {{"window", "int", "", "ticks", "in [1, 100000]"}}, "how many past inputs are averaged"}};
  }
  Values CallMethod(const std::string& method, const Values& a) override {
    if (method == "filter") {
      const math::Vector2 v = filter_.Filter(math::Vector2(Number(a, 0), Number(a, 1)));
      return {v.x(), v.y()};
    }
    if (method == "reset") filter_.Reset();
    else if (method == "set_alpha") filter_.SetAlpha(Alpha(Number(a, 0)));
    else if (method == "set_window") filter_.SetWindow(Window(Integer(a, 0)));
    else return CCI_Utility::CallMethod(method, a);
    return {};
  }
  // Its ring buffer of `window` 2D vectors, and the rest.
  std::size_t Footprint() const override { return 64 + 16 * filter_.Window(); }

 private:
  static double Alpha(double alpha) {
    if (!(alpha > 0 && alpha < 1)) throw InputError("alpha: expected a number in the open interval (0, 1), found " + std::to_string(alpha));
    return alpha;
  }
  static std::size_t Window(std::int64_t window) {
    if (window < 1 || window > kMaxWindow)
      throw InputError("window: expected 1 to 100000 ticks, found " + std::to_string(window));
    return static_cast<std::size_t>(window);
  }
  FilterVector filter_;
};

}  // namespace
}  // namespace swarmanoid::behaviors

namespace b = swarmanoid::behaviors;

// --- Foot-bot behaviors ----------------------------------------------------------------------
SWARMANOID_REGISTER_BEHAVIOR(b::RandomWalk,
                             {.name = "random_walk",
                              .short_description = "Rotate for a random time, then go straight for a random time",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::ObstacleAvoidance,
                             {.name = "obstacle_avoidance",
                              .short_description = "Turn away from what the proximity ring sees (dummy or vector method)",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::GoToLED,
                             {.name = "go_to_led",
                              .short_description = "Drive towards the closest blob of one colour (filtered)",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::GoToLight,
                             {.name = "go_to_light",
                              .short_description = "Steer towards the strongest light reading",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::RandomWalkAvoidance,
                             {.name = "random_walk_avoidance",
                              .short_description = "Random walk, then obstacle avoidance, in sequence (diffusion)",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::FollowLEDChain,
                             {.name = "follow_led_chain",
                              .short_description = "Follow a chain of LEDs: white, then green, then cyan",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::PhatBotFollowChain,
                             {.name = "phatbot_follow_chain",
                              .short_description = "Phat-bot follow chain: the back-slot robot follows the LED chain",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::Assemble,
                             {.name = "assemble",
                              .short_description = "Find a free slot of the hand-bot and grip it (phat-bot)",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::Push,
                             {.name = "push",
                              .short_description = "Gripped to the hand-bot, push the phat-bot to the light",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::Pull,
                             {.name = "pull",
                              .short_description = "Gripped to the hand-bot, pull the phat-bot to the light",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::AssembleAndMove,
                             {.name = "assemble_and_move",
                              .short_description = "Assemble the phat-bot, then push or pull it to the light",
                              .author = "swarmanoid"})

// --- Hand-bot behaviors ----------------------------------------------------------------------
SWARMANOID_REGISTER_BEHAVIOR(b::HandBotSlots,
                             {.name = "handbot_slots",
                              .short_description = "Light the three assembly slots on the LED ring (phat-bot)",
                              .author = "swarmanoid"})
SWARMANOID_REGISTER_BEHAVIOR(b::HandBotPushCue,
                             {.name = "handbot_push_cue",
                              .short_description = "The slots, plus a sideways cue when a gripper sees an obstacle",
                              .author = "swarmanoid"})

// --- Utilities -------------------------------------------------------------------------------
SWARMANOID_REGISTER_UTILITY(b::WheelsFromDirection,
                            {.name = "wheels_from_direction",
                             .short_description = "SetWheelsSpeedFromVector's rule for a direction: -> left, right (cm/s)",
                             .author = "swarmanoid",
                             .parameters = {{"speed", "double", "", "cm/s", "the speed along the direction"},
                                            {"direction", "double", "", "rad", "robot frame, CCW from the front"},
                                            b::kModeSpec}})
SWARMANOID_REGISTER_UTILITY(b::WheelsFromVector,
                            {.name = "wheels_from_vector",
                             .short_description = "SetWheelsSpeedFromVector: -> left, right (cm/s)",
                             .author = "swarmanoid",
                             .parameters = {{"x", "double", "", "cm/s", "robot frame: to the front"},
                                            {"y", "double", "", "cm/s", "robot frame: to the left"},
                                            {"max_speed", "double", "", "cm/s", "the cap on the vector's length"},
                                            b::kModeSpec}})
SWARMANOID_REGISTER_UTILITY(b::ProximityAngle,
                            {.name = "proximity_angle",
                             .short_description = "GetProximityAngle: the angle of a ring's sensor -> rad",
                             .author = "swarmanoid",
                             .parameters = {{"index", "index", "", "", "the sensor, counter-clockwise from the front"},
                                            {"count", "int", "", "", "the sensors of the ring"}}})
SWARMANOID_REGISTER_UTILITY(b::FilterVectorUtility,
                            {.name = "filter_vector",
                             .short_description = "FilterVector: a moving average of 2D vectors favouring the newest",
                             .long_description = "An object: filter(x, y) -> x, y; reset(); set_alpha(alpha); "
                                                 "set_window(window).",
                             .author = "swarmanoid",
                             .parameters = {{"alpha", "double", "", "", "the weight of the newest input, in (0, 1)"},
                                            {"window", "int", "", "ticks", "past inputs averaged, 1 to 100000"}}})
