#pragma once
// A robot's devices, described once. Each robot's home (common/robots/<robot>/<robot>_devices.h)
// has a device table: an X-macro list with one row per device,
//
//   #define SWARMANOID_FOOTBOT_DEVICES(SENSOR, ACTUATOR)
//     SENSOR(kProximity, "footbot_proximity", CCI_FootBotProximitySensor, proximity)
//     ...
//     ACTUATOR(kWheels, "differential_steering", CCI_DifferentialSteeringActuator, wheels)
//
// (each line but the last ending in a backslash), whose columns are the device's id in the robot
// state's enum, its XML element (the name its controller looks it up by), its CCI interface,
// and its name in code (test rigs). The rest is derived from the rows:
//
//   the robot state         enum, names, lookup, snapshot, desires, read, apply, copies
//                           (common/behavioral_toolkit/robot_state_of.h)
//   the HIL codecs          every row whose interface has a HilCodec (common/hil/device_codec.cpp)
//   robot-side devices      OpenSensor<interface>, which the transports (and tests) fill
//   the test rigs           tests/unit/robot_rig.h
//   the simulator           the devices the robot's entity type says it carries
//   the Lua binding         the devices that tell a Lua controller which robot it drives
//
// What a row needs of its interface is written once per interface, next to the interface: how
// a robot state holds it (SensorTraits, ActuatorTraits), how it crosses the HIL wire
// (HilCodec), its open form (OpenSensor). Adding a device of an existing interface to a robot is
// one row; a new kind of device is its interface, those few definitions, and one row.
//
// SWARMANOID_DEFINE_DEVICE_TABLE(Enum, Table, "robot-type", LIST) defines, in the current
// namespace,
//   enum class Enum : std::uint8_t { <sensor ids>..., <actuator ids>..., kCount };
//   struct Table { using Device = Enum; using Rows = DeviceRows<SensorRow<I>..., ActuatorRow<I>...>;
//                  kRobot, kSize, kNumSensors, kNames };
// numbering the sensors first whatever the order of the rows.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/control_interface/ci_sensor.h"

namespace swarmanoid {

template <typename I>
struct SensorRow {
  static_assert(std::is_base_of_v<CCI_Sensor, I>, "a SENSOR row names a CCI sensor interface");
  using Interface = I;
  static constexpr bool kIsSensor = true;
};

template <typename I>
struct ActuatorRow {
  static_assert(std::is_base_of_v<CCI_Actuator, I>, "an ACTUATOR row names a CCI actuator interface");
  using Interface = I;
  static constexpr bool kIsSensor = false;
};

template <typename... Rows>
struct DeviceRows {
  static constexpr std::size_t kSize = sizeof...(Rows);
};

namespace detail {
// The rows after a leading sentinel (the X-macro writes ", Row" for each row).
template <typename Sentinel, typename... Rows>
struct RowsAfter {
  using Type = DeviceRows<Rows...>;
};

// Whether names[begin, end) has no name twice.
template <std::size_t N>
constexpr bool UniqueNames(const std::array<const char*, N>& names, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i)
    for (std::size_t j = i + 1; j < end; ++j)
      if (std::string_view(names[i]) == std::string_view(names[j])) return false;
  return true;
}
}  // namespace detail

// The XML names of a table's devices, each once (a sensor and an actuator may share one), in
// the table's order: what the robot's entity type says it carries.
template <typename Table>
std::vector<std::string> DeviceNames() {
  std::vector<std::string> names;
  for (const char* name : Table::kNames) {
    bool seen = false;
    for (const auto& n : names) seen = seen || n == name;
    if (!seen) names.emplace_back(name);
  }
  return names;
}

}  // namespace swarmanoid

#define SWARMANOID_DEVICE_IGNORE_(id, name, type, member)
#define SWARMANOID_DEVICE_ID_(id, name, type, member) id,
#define SWARMANOID_DEVICE_NAME_(id, name, type, member) name,
#define SWARMANOID_DEVICE_ONE_(id, name, type, member) +1
#define SWARMANOID_DEVICE_SENSOR_ROW_(id, name, type, member) , ::swarmanoid::SensorRow<type>
#define SWARMANOID_DEVICE_ACTUATOR_ROW_(id, name, type, member) , ::swarmanoid::ActuatorRow<type>

#define SWARMANOID_DEFINE_DEVICE_TABLE(ENUM, TABLE, ROBOT, LIST)                                       \
  enum class ENUM : std::uint8_t {                                                                     \
    LIST(SWARMANOID_DEVICE_ID_, SWARMANOID_DEVICE_IGNORE_)                                             \
    LIST(SWARMANOID_DEVICE_IGNORE_, SWARMANOID_DEVICE_ID_) kCount                                      \
  };                                                                                                   \
  struct TABLE {                                                                                       \
    using Device = ENUM;                                                                               \
    using Rows = ::swarmanoid::detail::RowsAfter<void LIST(SWARMANOID_DEVICE_SENSOR_ROW_,              \
                                                           SWARMANOID_DEVICE_IGNORE_)                  \
                                                     LIST(SWARMANOID_DEVICE_IGNORE_,                   \
                                                          SWARMANOID_DEVICE_ACTUATOR_ROW_)>::Type;     \
    static constexpr const char* kRobot = ROBOT;                                                       \
    static constexpr std::size_t kSize = static_cast<std::size_t>(ENUM::kCount);                      \
    static constexpr std::size_t kNumSensors = 0 LIST(SWARMANOID_DEVICE_ONE_, SWARMANOID_DEVICE_IGNORE_); \
    static constexpr std::array<const char*, kSize> kNames = {                                         \
        LIST(SWARMANOID_DEVICE_NAME_, SWARMANOID_DEVICE_IGNORE_)                                       \
            LIST(SWARMANOID_DEVICE_IGNORE_, SWARMANOID_DEVICE_NAME_)};                                 \
    static_assert(::swarmanoid::detail::UniqueNames(kNames, 0, kNumSensors),                          \
                  "a robot has at most one sensor per XML name");                                      \
    static_assert(::swarmanoid::detail::UniqueNames(kNames, kNumSensors, kSize),                      \
                  "a robot has at most one actuator per XML name");                                    \
  };
