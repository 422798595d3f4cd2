#pragma once
// CCI_RobotState: the complete sensor and actuator space of one robot, as a value.
//
// One tick of a behavior controller:
//   ReadState()   snapshot every configured sensor; forget last tick's actuator desires
//   behaviors     read the snapshot, write *desired* actuator values (a later write wins)
//   ApplyState()  write to the actuators only what was desired this tick; an actuator nobody
//                 touched keeps its default (wheels stop, LEDs keep their colours)
//
// Copying a state is how parallel behaviors get private states: a copy shares the robot's
// devices (pointers) but has its own snapshot and desires. The robot-specific states
// (CCI_FootBotState, ...) derive from this class through RobotStateOf (robot_state_of.h), which
// builds them from the robot's device table.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/utility/color.h"
#include "common/utility/random.h"

namespace swarmanoid {

class CCI_RobotState {
 public:
  virtual ~CCI_RobotState();

  virtual void ReadState() = 0;
  virtual void ApplyState() = 0;

  // The controller's tick when ReadState last ran (ticks).
  std::uint64_t Tick() const { return tick_; }
  // The robot's controller stream (shared by all copies); LogicError when the state was not
  // built from a controller and no stream was given.
  RandomStream& Random() const;
  // Hand-made states (tests): a stream of their own.
  void UseRandomStream(RandomStream& stream) { random_ = &stream; }
  // The robot's id, "" for a state built without a controller.
  const std::string& RobotId() const;
  // Where state machines record their transitions (the controller's StateChanges()), or null.
  std::vector<CCI_Controller::StateChange>* StateChangeSink() const { return state_changes_; }

 protected:
  CCI_RobotState() = default;
  explicit CCI_RobotState(CCI_Controller& controller);
  CCI_RobotState(const CCI_RobotState&) = default;
  CCI_RobotState& operator=(const CCI_RobotState&) = default;

  // Refreshes the tick from the controller (called by ReadState).
  void ReadTick() {
    if (controller_) tick_ = controller_->Tick();
  }
  // The error for a device the controller did not configure.
  [[noreturn]] static void ThrowAbsent(const char* robot, const char* device, bool is_sensor);

  // Looks a configured device up; null when the controller did not configure it.
  template <typename T>
  static T* FindSensor(CCI_Controller& controller, const char* name) {
    return controller.HasSensor(name) ? &controller.GetSensor<T>(name) : nullptr;
  }
  template <typename T>
  static T* FindActuator(CCI_Controller& controller, const char* name) {
    return controller.HasActuator(name) ? &controller.GetActuator<T>(name) : nullptr;
  }

  CCI_Controller* controller_ = nullptr;
  RandomStream* random_ = nullptr;
  std::vector<CCI_Controller::StateChange>* state_changes_ = nullptr;
  std::uint64_t tick_ = 0;
};

// Desired LED colours, per LED, with a mask of which were set this tick (the robot's ring size
// is read from the actuator; at most kMaxLEDs).
class LEDsDesire {
 public:
  static constexpr std::size_t kMaxLEDs = 32;

  void Bind(std::size_t num_leds);  // InputError when num_leds > kMaxLEDs
  std::size_t NumLEDs() const { return num_leds_; }
  void SetSingle(std::size_t index, Color color);  // InputError when index >= NumLEDs()
  void SetAll(Color color);
  // Whether LED i was set this tick; Get(i) is its colour then.
  bool IsSet(std::size_t index) const { return index < num_leds_ && (mask_ >> index) & 1u; }
  Color Get(std::size_t index) const { return colors_[index]; }
  bool Any() const { return mask_ != 0; }
  void Clear() { mask_ = 0; }
  void Override(const LEDsDesire& later);
  void Apply(CCI_LEDsActuator& leds) const;

 private:
  std::array<Color, kMaxLEDs> colors_{};
  std::uint32_t mask_ = 0;
  std::size_t num_leds_ = 0;
};

// Desired range-and-bearing payload bytes, with a mask of which were set this tick.
class RangeAndBearingDesire {
 public:
  void SetData(const RangeAndBearingPayload& data);
  void SetByte(std::size_t index, std::uint8_t value);  // InputError when out of range
  bool IsSet(std::size_t index) const { return (mask_ >> index) & 1u; }
  std::uint8_t Get(std::size_t index) const { return data_[index]; }
  bool Any() const { return mask_ != 0; }
  void Clear() { mask_ = 0; }
  void Override(const RangeAndBearingDesire& later);
  void Apply(CCI_RangeAndBearingActuator& actuator) const;

 private:
  static_assert(kRangeAndBearingPayloadSize <= 32, "the mask holds 32 bytes");
  RangeAndBearingPayload data_{};
  std::uint32_t mask_ = 0;
};

// One actuator's desire of a plain value type, with its "set this tick" flag.
template <typename T>
struct Desire {
  T value{};
  bool set = false;

  void Set(const T& v) {
    value = v;
    set = true;
  }
  void Override(const Desire& later) {
    if (later.set) *this = later;
  }
  void Clear() { set = false; }
  bool Any() const { return set; }
  // The value desired this tick, nullopt when none was.
  std::optional<T> Desired() const { return set ? std::optional<T>(value) : std::nullopt; }
};

}  // namespace swarmanoid
