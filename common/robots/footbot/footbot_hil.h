#pragma once
// How the foot-bot's own devices cross the HIL wire (common/hil/device_codec.h). Layouts:
// "n x (a, b)" means n repetitions of the fields a, b (f64 unless said otherwise).
#include "common/hil/device_codec.h"
#include "common/robots/footbot/footbot_devices.h"

namespace swarmanoid::hil {

// footbot_proximity: 24 x (value, angle rad)
template <>
struct HilCodec<CCI_FootBotProximitySensor> {
  static constexpr DeviceCode kCode{1};
  static void Encode(const CCI_FootBotProximitySensor& sensor, ByteWriter& out);
  static void Decode(ByteReader& in, OpenSensor<CCI_FootBotProximitySensor>& sensor);
};

// footbot_light: 24 x (value, angle rad)
template <>
struct HilCodec<CCI_FootBotLightSensor> {
  static constexpr DeviceCode kCode{2};
  static void Encode(const CCI_FootBotLightSensor& sensor, ByteWriter& out);
  static void Decode(ByteReader& in, OpenSensor<CCI_FootBotLightSensor>& sensor);
};

// footbot_motor_ground: 8 x (value, offset x m, offset y m)
template <>
struct HilCodec<CCI_FootBotMotorGroundSensor> {
  static constexpr DeviceCode kCode{3};
  static void Encode(const CCI_FootBotMotorGroundSensor& sensor, ByteWriter& out);
  static void Decode(ByteReader& in, OpenSensor<CCI_FootBotMotorGroundSensor>& sensor);
};

// footbot_beacon: r u8, g u8, b u8
template <>
struct HilCodec<CCI_FootBotBeaconActuator> {
  static constexpr DeviceCode kCode{103};
  static void Encode(const CCI_FootBotBeaconActuator& beacon, ByteWriter& out);
  static void Decode(ByteReader& in, CCI_FootBotBeaconActuator& beacon);
};

}  // namespace swarmanoid::hil
