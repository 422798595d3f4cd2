#include "common/behavioral_toolkit/ci_robot_state.h"

#include <string>

#include "common/utility/errors.h"

namespace swarmanoid {

CCI_RobotState::~CCI_RobotState() = default;

CCI_RobotState::CCI_RobotState(CCI_Controller& controller)
    : controller_(&controller),
      random_(&controller.Random()),
      state_changes_(&controller.StateChanges()),
      tick_(controller.Tick()) {}

RandomStream& CCI_RobotState::Random() const {
  if (!random_)
    throw LogicError("this robot state has no random stream: build it from a controller, or "
                     "give it one with UseRandomStream()");
  return *random_;
}

const std::string& CCI_RobotState::RobotId() const {
  static const std::string kNone;
  return controller_ ? controller_->Id() : kNone;
}

void CCI_RobotState::ThrowAbsent(const char* robot, const char* device, bool is_sensor) {
  throw InputError(std::string("the ") + robot + " state has no '" + device +
                   "': add it to the controller's " + (is_sensor ? "<sensors>" : "<actuators>"));
}

void LEDsDesire::Bind(std::size_t num_leds) {
  if (num_leds > kMaxLEDs)
    throw InputError("the LED ring has " + std::to_string(num_leds) +
                     " LEDs; robot states handle at most " + std::to_string(kMaxLEDs));
  num_leds_ = num_leds;
}

void LEDsDesire::SetSingle(std::size_t index, Color color) {
  if (index >= num_leds_)
    throw InputError("LED index " + std::to_string(index) + " out of range (the ring has " +
                     std::to_string(num_leds_) + " LEDs)");
  colors_[index] = color;
  mask_ |= 1u << index;
}

void LEDsDesire::SetAll(Color color) {
  for (std::size_t i = 0; i < num_leds_; ++i) colors_[i] = color;
  mask_ = num_leds_ == 32 ? ~0u : (1u << num_leds_) - 1u;
}

void LEDsDesire::Override(const LEDsDesire& later) {
  for (std::size_t i = 0; i < num_leds_; ++i)
    if (later.IsSet(i)) colors_[i] = later.colors_[i];
  mask_ |= later.mask_;
}

void LEDsDesire::Apply(CCI_LEDsActuator& leds) const {
  if (mask_ == 0) return;
  // The ring's size may have changed since Bind (a host resizing it): write what fits.
  const std::size_t n = leds.NumLEDs() < num_leds_ ? leds.NumLEDs() : num_leds_;
  for (std::size_t i = 0; i < n; ++i)
    if (IsSet(i)) leds.SetSingleColor(i, colors_[i]);
}

void RangeAndBearingDesire::SetData(const RangeAndBearingPayload& data) {
  data_ = data;
  mask_ = (1u << kRangeAndBearingPayloadSize) - 1u;
}

void RangeAndBearingDesire::SetByte(std::size_t index, std::uint8_t value) {
  if (index >= kRangeAndBearingPayloadSize)
    throw InputError("range-and-bearing payload byte " + std::to_string(index) +
                     " out of range (the payload has " +
                     std::to_string(kRangeAndBearingPayloadSize) + " bytes)");
  data_[index] = value;
  mask_ |= 1u << index;
}

void RangeAndBearingDesire::Override(const RangeAndBearingDesire& later) {
  for (std::size_t i = 0; i < kRangeAndBearingPayloadSize; ++i)
    if (later.IsSet(i)) data_[i] = later.data_[i];
  mask_ |= later.mask_;
}

void RangeAndBearingDesire::Apply(CCI_RangeAndBearingActuator& actuator) const {
  if (mask_ == 0) return;
  RangeAndBearingPayload data = actuator.GetData();
  for (std::size_t i = 0; i < kRangeAndBearingPayloadSize; ++i)
    if (IsSet(i)) data[i] = data_[i];
  actuator.SetData(data);
}

}  // namespace swarmanoid
