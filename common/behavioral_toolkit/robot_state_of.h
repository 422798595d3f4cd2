#pragma once
// RobotStateOf<Table>: the part of a robot state (ci_robot_state.h) that follows from the robot's
// device table (common/control_interface/device_table.h): for each row a slot
//
//   sensor row     the device (null when the controller did not configure it), the snapshot
//                  ReadState takes of it (SensorTraits), and an on/off desire (cameras)
//   actuator row   the device and the desire behaviors write (ActuatorTraits)
//
// kept in one tuple in the table's order, and the loops over them: lookup by XML name at
// construction, ReadState, ApplyState, copying desires back, clearing them. A robot's state
// (CCI_FootBotState, ...) derives from it and adds its named getters and setters, each one line
// over Snapshot<id>() and DesireOf<id>(). Copies share the devices (pointers) and own their
// snapshot and desires; copying never allocates.
#include <bitset>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "common/behavioral_toolkit/ci_robot_state.h"
#include "common/behavioral_toolkit/device_traits.h"
#include "common/control_interface/device_table.h"

namespace swarmanoid {

template <typename TTable>
class RobotStateOf : public CCI_RobotState {
 public:
  using Table = TTable;  // the robot's device table
  using Device = typename Table::Device;
  static constexpr std::size_t kNumDevices = Table::kSize;

  // The XML name of a device ("footbot_proximity").
  static const char* DeviceName(Device device) { return Table::kNames[static_cast<std::size_t>(device)]; }
  static constexpr bool IsSensor(Device device) { return static_cast<std::size_t>(device) < Table::kNumSensors; }
  // Whether the controller configured the device.
  bool Has(Device device) const { return present_[static_cast<std::size_t>(device)]; }

  void ReadState() override {
    ReadTick();
    ClearDesires();
    dropped_ = 0;
    ForEachSlot([this](auto& slot, std::size_t) {
      using S = std::remove_reference_t<decltype(slot)>;
      if (!slot.device) return;
      if constexpr (S::kIsSensor) {
        dropped_ += SensorTraits<typename S::Interface>::Read(*slot.device, slot.snapshot);
      } else if constexpr (requires { ActuatorTraits<typename S::Interface>::Bind(*slot.device, slot.desire); }) {
        ActuatorTraits<typename S::Interface>::Bind(*slot.device, slot.desire);
      }
    });
  }

  void ApplyState() override {
    ForEachSlot([](auto& slot, std::size_t) {
      using S = std::remove_reference_t<decltype(slot)>;
      if (!slot.device) return;
      if constexpr (S::kIsSensor) {
        if (slot.on.set) {
          if (slot.on.value)
            slot.device->Enable();
          else
            slot.device->Disable();
        }
      } else {
        ActuatorTraits<typename S::Interface>::Apply(*slot.device, slot.desire);
      }
    });
  }

  // Whether any desire was set this tick.
  bool AnyDesire() const {
    bool any = false;
    ForEachSlot([&any](const auto& slot, std::size_t) {
      using S = std::remove_cvref_t<decltype(slot)>;
      if constexpr (S::kIsSensor)
        any = any || slot.on.Any();
      else
        any = any || slot.desire.Any();
    });
    return any;
  }
  // Forgets every desire of this tick.
  void ClearDesires() {
    ForEachSlot([](auto& slot, std::size_t) {
      using S = std::remove_reference_t<decltype(slot)>;
      if constexpr (S::kIsSensor)
        slot.on.Clear();
      else
        slot.desire.Clear();
    });
  }
  // Items dropped at the last ReadState because a fixed capacity was full.
  std::size_t Dropped() const { return dropped_; }

 protected:
  // A state with no devices (every getter and setter throws), for tests that only copy states.
  RobotStateOf() = default;
  // The devices `controller` configured, looked up by their XML names.
  explicit RobotStateOf(CCI_Controller& controller) : CCI_RobotState(controller) {
    ForEachSlot([&](auto& slot, std::size_t i) {
      using S = std::remove_reference_t<decltype(slot)>;
      if constexpr (S::kIsSensor) {
        slot.device = FindSensor<typename S::Interface>(controller, Table::kNames[i]);
      } else {
        slot.device = FindActuator<typename S::Interface>(controller, Table::kNames[i]);
        if constexpr (requires { ActuatorTraits<typename S::Interface>::Bind(*slot.device, slot.desire); })
          if (slot.device) ActuatorTraits<typename S::Interface>::Bind(*slot.device, slot.desire);
      }
      present_[i] = slot.device != nullptr;
    });
  }
  RobotStateOf(const RobotStateOf&) = default;
  RobotStateOf& operator=(const RobotStateOf&) = default;

  // Takes every desire `later` set, keeping ours where it set nothing: how a combiner writes a
  // parallel behavior's copy back (the same rule as sequential composition).
  void OverrideDesiresFrom(const RobotStateOf& later) {
    ForEachSlotWith(later, [](auto& slot, const auto& other) {
      using S = std::remove_reference_t<decltype(slot)>;
      if constexpr (S::kIsSensor)
        slot.on.Override(other.on);
      else
        slot.desire.Override(other.desire);
    });
  }

  // An InputError naming the device when the controller did not configure it.
  void Require(Device device) const {
    if (!Has(device)) [[unlikely]]
      ThrowAbsent(Table::kRobot, DeviceName(device), IsSensor(device));
  }
  // Sensor `d`'s snapshot (as of the last ReadState).
  template <Device d>
  const auto& Snapshot() const {
    static_assert(IsSensor(d), "Snapshot() is for sensors");
    Require(d);
    return Slot<d>().snapshot;
  }
  // Actuator `d`'s desire: to write (InputError when absent), and to read (unchecked: an
  // absent actuator has nothing desired).
  template <Device d>
  auto& DesireOf() {
    static_assert(!IsSensor(d), "DesireOf() is for actuators");
    Require(d);
    return Slot<d>().desire;
  }
  template <Device d>
  const auto& DesireOf() const {
    static_assert(!IsSensor(d), "DesireOf() is for actuators");
    return Slot<d>().desire;
  }
  // Sensor `d`'s on/off desire (cameras switch on and off).
  template <Device d>
  swarmanoid::Desire<bool>& SwitchOf() {
    static_assert(IsSensor(d), "SwitchOf() is for sensors");
    Require(d);
    return Slot<d>().on;
  }

 private:
  template <typename Row>
  struct SlotOf;
  template <typename I>
  struct SlotOf<SensorRow<I>> {
    using Interface = I;
    static constexpr bool kIsSensor = true;
    I* device = nullptr;
    typename SensorTraits<I>::Snapshot snapshot{};
    swarmanoid::Desire<bool> on;
  };
  template <typename I>
  struct SlotOf<ActuatorRow<I>> {
    using Interface = I;
    static constexpr bool kIsSensor = false;
    I* device = nullptr;
    typename ActuatorTraits<I>::Desire desire{};
  };
  template <typename Rows>
  struct SlotsOf;
  template <typename... Rows>
  struct SlotsOf<DeviceRows<Rows...>> {
    using Type = std::tuple<SlotOf<Rows>...>;
  };
  using Slots = typename SlotsOf<typename Table::Rows>::Type;

  template <Device d>
  auto& Slot() {
    return std::get<static_cast<std::size_t>(d)>(slots_);
  }
  template <Device d>
  const auto& Slot() const {
    return std::get<static_cast<std::size_t>(d)>(slots_);
  }
  template <typename F>
  void ForEachSlot(F&& f) {
    [&]<std::size_t... i>(std::index_sequence<i...>) { (f(std::get<i>(slots_), i), ...); }(
        std::make_index_sequence<kNumDevices>{});
  }
  template <typename F>
  void ForEachSlot(F&& f) const {
    [&]<std::size_t... i>(std::index_sequence<i...>) { (f(std::get<i>(slots_), i), ...); }(
        std::make_index_sequence<kNumDevices>{});
  }
  template <typename F>
  void ForEachSlotWith(const RobotStateOf& other, F&& f) {
    [&]<std::size_t... i>(std::index_sequence<i...>) { (f(std::get<i>(slots_), std::get<i>(other.slots_)), ...); }(
        std::make_index_sequence<kNumDevices>{});
  }

  static_assert(std::tuple_size_v<Slots> == kNumDevices, "one slot per device");

  Slots slots_;
  std::bitset<kNumDevices> present_;
  std::size_t dropped_ = 0;
};

}  // namespace swarmanoid
