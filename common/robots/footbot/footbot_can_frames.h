#pragma once
// The boards' CAN bus: one message layout per device, between the i.MX31 main board (which runs
// the controller) and the sensor and actuator micro-controllers. Classic CAN 2.0A frames
// (11-bit identifiers, at most 8 data bytes), as Linux SocketCAN carries them; the layouts are
// written down in docs/real-robot.md, and this file is the one place that encodes them.
//
// One tick on the bus:
//
//   main board                                   micro-controllers
//     | --- SYNC 0x080 {tick u32} --------------> |  each samples its sensors
//     | <-- reports 0x200..0x241 ---------------- |  one group of readings per frame
//     |     (main board: decode, ControlStep)     |
//     | --- commands 0x100..0x120 --------------> |  wheels, LEDs, beacon
//
// Lower identifiers win arbitration: SYNC first, then commands, then reports. Multi-byte fields
// are little-endian. Readings in [0, 1] travel as u16 fractions of 65535; speeds as i16 in
// units of 0.01 cm/s (so +-327.67 cm/s); distances as i16 in units of 0.001 cm.
//
// Portable code (no Linux header): the SocketCAN transport in real_robot/ copies these frames
// to and from struct can_frame. Both directions are here, the micro-controllers' side too, so
// that tests (and a bus simulator) can play the firmware.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/robots/footbot/footbot_devices.h"

namespace swarmanoid::hil::can {

struct Frame {
  std::uint32_t id = 0;  // 11-bit standard identifier
  std::uint8_t dlc = 0;  // data length, 0 to 8
  std::array<std::uint8_t, 8> data{};
  bool operator==(const Frame&) const = default;
};

// Identifiers.
inline constexpr std::uint32_t kSync = 0x080;             // main board: {tick u32}
inline constexpr std::uint32_t kWheels = 0x100;           // {left i16, right i16} 0.01 cm/s
inline constexpr std::uint32_t kLEDs = 0x110;             // {first u8, 1 or 2 x (r, g, b)}
inline constexpr std::uint32_t kBeacon = 0x120;           // {r, g, b}
inline constexpr std::uint32_t kProximity = 0x200;        // +g, g = 0..5: sensors 4g..4g+3, u16 each
inline constexpr std::uint32_t kLight = 0x210;            // +g, g = 0..5: as proximity
inline constexpr std::uint32_t kMotorGround = 0x220;      // +g, g = 0..1: sensors 4g..4g+3
inline constexpr std::uint32_t kWheelsOdometry = 0x230;   // {v left, v right i16 0.01 cm/s, d left, d right i16 0.001 cm}
inline constexpr std::uint32_t kBattery = 0x240;          // {charge u16 fraction, time left u16 s, 0xffff unknown}

// Fixed-point conversions (saturating; NaN becomes 0).
std::uint16_t ToFraction(double value);  // [0, 1] -> 0..65535
double FromFraction(std::uint16_t raw);
std::int16_t ToFixed(double value, double unit);  // value / unit, rounded, saturated to i16
double FromFixed(std::int16_t raw, double unit);

// --- main board -> micro-controllers ----------------------------------------------------------
Frame EncodeSync(std::uint32_t tick);
Frame EncodeWheels(const CCI_DifferentialSteeringActuator& wheels);
void EncodeLEDs(const CCI_LEDsActuator& leds, std::vector<Frame>& out);
Frame EncodeBeacon(const CCI_FootBotBeaconActuator& beacon);

// --- micro-controllers -> main board ----------------------------------------------------------
// The frames one tick's report takes (what the firmware sends; tests and bus simulators use it).
void EncodeProximityReport(const std::array<double, CCI_FootBotProximitySensor::kNumSensors>& values,
                           std::vector<Frame>& out);
void EncodeLightReport(const std::array<double, CCI_FootBotLightSensor::kNumSensors>& values,
                       std::vector<Frame>& out);
void EncodeMotorGroundReport(const std::array<double, CCI_FootBotMotorGroundSensor::kNumSensors>& values,
                             std::vector<Frame>& out);
Frame EncodeOdometryReport(const CCI_DifferentialSteeringSensor::Reading& reading);
Frame EncodeBatteryReport(const CCI_BatterySensor::Reading& reading);

// Decoding on the main board: a frame is offered to each device; the one it belongs to takes it
// and returns true. A frame with the right identifier but the wrong length is a HilError.
bool Decode(const Frame& frame, OpenSensor<CCI_FootBotProximitySensor>& sensor);
bool Decode(const Frame& frame, OpenSensor<CCI_FootBotLightSensor>& sensor);
bool Decode(const Frame& frame, OpenSensor<CCI_FootBotMotorGroundSensor>& sensor);
bool Decode(const Frame& frame, OpenSensor<CCI_DifferentialSteeringSensor>& sensor);
bool Decode(const Frame& frame, OpenSensor<CCI_BatterySensor>& sensor);
// The micro-controllers' side of the commands (tests, bus simulators).
bool Decode(const Frame& frame, CCI_DifferentialSteeringActuator& wheels);
bool Decode(const Frame& frame, CCI_LEDsActuator& leds);
bool Decode(const Frame& frame, CCI_FootBotBeaconActuator& beacon);
// How many report frames of each group a tick brings (the transport waits for all of them).
inline constexpr std::size_t kProximityFrames = 6, kLightFrames = 6, kMotorGroundFrames = 2;

}  // namespace swarmanoid::hil::can
