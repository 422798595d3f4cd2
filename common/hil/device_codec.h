#pragma once
// Device codecs: how each CCI device's data crosses the HIL wire.
//
//   sensors:   simulator --Encode(CCI interface, public getters)--> bytes --Decode--> robot device
//   actuators: robot     --Encode(CCI interface, public getters)--> bytes --Decode(public
//              setters)--> simulator's device (and, once, the simulator's initial state to the
//              robot in Welcome)
//
// Both sides compile this file, so both agree on every byte. Numbers are exact: doubles travel
// as IEEE-754 bit patterns, so the robot's controller computes with the simulator's very readings.
//
// A codec is written once per CCI interface, as a HilCodec<Interface> specialization: here for
// the interfaces several robots share, in common/robots/<robot>/<robot>_hil.h for a robot's own.
// The codec tables below are derived from the robots' device tables: every row, of any robot,
// whose interface has a HilCodec, under the row's XML name. Adding a codec: give it a new code
// (never reuse one), write its Encode/Decode; a sensor's Decode fills the interface's
// OpenSensor. Changing a layout means bumping kProtocolVersion.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_sensor.h"
#include "common/hil/wire.h"

namespace swarmanoid::hil {

// A device's wire code, stable across versions (each HilCodec's kCode; never reused).
enum class DeviceCode : std::uint16_t {};

// HilCodec<I>, for a CCI interface I:
//   static constexpr DeviceCode kCode;
//   static void Encode(const I&, ByteWriter&);
//   sensors:   static void Decode(ByteReader&, OpenSensor<I>&)   HilError on a malformed block
//   actuators: static void Decode(ByteReader&, I&)               through the public setters;
//              HilError on a malformed block or a size the device cannot take
// The primary template has none of these: the interface has no codec.
template <typename I>
struct HilCodec {};

struct SensorCodec {
  std::string_view name;  // the XML element, as the controller's GetSensor<T>(name)
  DeviceCode code;
  // Simulator side: from any implementation of the device's CCI interface. LogicError when
  // `sensor` does not implement it.
  void (*encode)(const CCI_Sensor& sensor, ByteWriter& out);
  // Robot side: into a device made by `make`. HilError on a malformed block.
  void (*decode)(ByteReader& in, CCI_Sensor& sensor);
  std::unique_ptr<CCI_Sensor> (*make)();
};

struct ActuatorCodec {
  std::string_view name;
  DeviceCode code;
  void (*encode)(const CCI_Actuator& actuator, ByteWriter& out);
  // Into any implementation, through the CCI interface's setters. HilError on a malformed
  // block or on a size the device cannot take (12 LED colours for a ring of 8).
  void (*decode)(ByteReader& in, CCI_Actuator& actuator);
  std::unique_ptr<CCI_Actuator> (*make)();
};

// Every robot's devices that have a codec, each name once (the robots in cmake/robots.cmake's
// order, each robot's devices in its table's order). LogicError if two codecs share a code.
const std::vector<SensorCodec>& SensorCodecs();
const std::vector<ActuatorCodec>& ActuatorCodecs();
// nullptr when the device has no codec.
const SensorCodec* FindSensorCodec(std::string_view name);
const ActuatorCodec* FindActuatorCodec(std::string_view name);
// "footbot_proximity, footbot_light, ..." for error messages.
std::string SensorCodecNames();
std::string ActuatorCodecNames();

// ---- The codecs of the devices several robots share ----

// differential_steering (sensor): velocity left, right cm/s, distance left, right cm, axle cm
template <>
struct HilCodec<CCI_DifferentialSteeringSensor> {
  static constexpr DeviceCode kCode{4};
  static void Encode(const CCI_DifferentialSteeringSensor& sensor, ByteWriter& out);
  static void Decode(ByteReader& in, OpenSensor<CCI_DifferentialSteeringSensor>& sensor);
};

// battery: available charge [0, 1], time left s
template <>
struct HilCodec<CCI_BatterySensor> {
  static constexpr DeviceCode kCode{5};
  static void Encode(const CCI_BatterySensor& sensor, ByteWriter& out);
  static void Decode(ByteReader& in, OpenSensor<CCI_BatterySensor>& sensor);
};

// positioning: position x, y, z m, orientation w, x, y, z
template <>
struct HilCodec<CCI_PositioningSensor> {
  static constexpr DeviceCode kCode{6};
  static void Encode(const CCI_PositioningSensor& sensor, ByteWriter& out);
  static void Decode(ByteReader& in, OpenSensor<CCI_PositioningSensor>& sensor);
};

// differential_steering (actuator): left cm/s, right cm/s
template <>
struct HilCodec<CCI_DifferentialSteeringActuator> {
  static constexpr DeviceCode kCode{101};
  static void Encode(const CCI_DifferentialSteeringActuator& wheels, ByteWriter& out);
  static void Decode(ByteReader& in, CCI_DifferentialSteeringActuator& wheels);
};

// leds: count u32, count x (r u8, g u8, b u8). A robot-side ring that is still empty takes the
// count it is sent (the simulator's ring size, in Welcome); otherwise the counts must agree.
template <>
struct HilCodec<CCI_LEDsActuator> {
  static constexpr DeviceCode kCode{102};
  static void Encode(const CCI_LEDsActuator& leds, ByteWriter& out);
  static void Decode(ByteReader& in, CCI_LEDsActuator& leds);
};

// ---- Helpers for the codecs ----

// r u8, g u8, b u8
void EncodeColor(const Color& color, ByteWriter& out);
Color DecodeColor(ByteReader& in);

}  // namespace swarmanoid::hil
