#include "common/robots/footbot/footbot_can_frames.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "common/hil/wire.h"

namespace swarmanoid::hil::can {
namespace {

void Put16(Frame& f, std::size_t at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
std::uint16_t Get16(const Frame& f, std::size_t at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}

void ExpectLength(const Frame& f, std::uint8_t dlc, const char* what) {
  if (f.dlc != dlc) {
    char id[8];
    std::snprintf(id, sizeof id, "0x%03x", static_cast<unsigned>(f.id));
    throw HilError(std::string("CAN frame ") + id + " (" + what + ") has " + std::to_string(f.dlc) +
                   " data bytes, expected " + std::to_string(dlc));
  }
}

// Groups of four u16 fractions: sensors 4g .. 4g+3 in frame base + g.
template <std::size_t N>
void EncodeGroups(std::uint32_t base, const std::array<double, N>& values, std::vector<Frame>& out) {
  for (std::size_t g = 0; g * 4 < N; ++g) {
    Frame f;
    f.id = base + static_cast<std::uint32_t>(g);
    f.dlc = 8;
    for (std::size_t k = 0; k < 4; ++k) Put16(f, 2 * k, ToFraction(values[4 * g + k]));
    out.push_back(f);
  }
}

template <typename Readings>
bool DecodeGroups(std::uint32_t base, const Frame& f, Readings& readings, const char* what) {
  const std::size_t groups = (readings.size() + 3) / 4;
  if (f.id < base || f.id >= base + groups) return false;
  ExpectLength(f, 8, what);
  const std::size_t g = f.id - base;
  for (std::size_t k = 0; k < 4 && 4 * g + k < readings.size(); ++k) readings[4 * g + k].value = FromFraction(Get16(f, 2 * k));
  return true;
}

}  // namespace

std::uint16_t ToFraction(double value) {
  if (!(value > 0.0)) return 0;
  if (value >= 1.0) return 65535;
  return static_cast<std::uint16_t>(std::lround(value * 65535.0));
}
double FromFraction(std::uint16_t raw) { return static_cast<double>(raw) / 65535.0; }

std::int16_t ToFixed(double value, double unit) {
  if (std::isnan(value)) return 0;
  const double scaled = std::round(value / unit);
  if (scaled >= 32767.0) return 32767;
  if (scaled <= -32768.0) return -32768;
  return static_cast<std::int16_t>(scaled);
}
double FromFixed(std::int16_t raw, double unit) { return static_cast<double>(raw) * unit; }

Frame EncodeSync(std::uint32_t tick) {
  Frame f;
  f.id = kSync;
  f.dlc = 4;
  Put16(f, 0, static_cast<std::uint16_t>(tick));
  Put16(f, 2, static_cast<std::uint16_t>(tick >> 16));
  return f;
}

Frame EncodeWheels(const CCI_DifferentialSteeringActuator& wheels) {
  Frame f;
  f.id = kWheels;
  f.dlc = 4;
  Put16(f, 0, static_cast<std::uint16_t>(ToFixed(wheels.LeftVelocity(), 0.01)));
  Put16(f, 2, static_cast<std::uint16_t>(ToFixed(wheels.RightVelocity(), 0.01)));
  return f;
}

void EncodeLEDs(const CCI_LEDsActuator& leds, std::vector<Frame>& out) {
  const auto& colors = leds.Colors();
  for (std::size_t first = 0; first < colors.size(); first += 2) {
    Frame f;
    f.id = kLEDs;
    f.data[0] = static_cast<std::uint8_t>(first);
    const std::size_t n = std::min<std::size_t>(2, colors.size() - first);
    for (std::size_t k = 0; k < n; ++k) {
      f.data[1 + 3 * k] = colors[first + k].r;
      f.data[2 + 3 * k] = colors[first + k].g;
      f.data[3 + 3 * k] = colors[first + k].b;
    }
    f.dlc = static_cast<std::uint8_t>(1 + 3 * n);
    out.push_back(f);
  }
}

Frame EncodeBeacon(const CCI_FootBotBeaconActuator& beacon) {
  Frame f;
  f.id = kBeacon;
  f.dlc = 3;
  const Color c = beacon.GetColor();
  f.data[0] = c.r;
  f.data[1] = c.g;
  f.data[2] = c.b;
  return f;
}

void EncodeProximityReport(const std::array<double, CCI_FootBotProximitySensor::kNumSensors>& values,
                           std::vector<Frame>& out) {
  EncodeGroups(kProximity, values, out);
}
void EncodeLightReport(const std::array<double, CCI_FootBotLightSensor::kNumSensors>& values,
                       std::vector<Frame>& out) {
  EncodeGroups(kLight, values, out);
}
void EncodeMotorGroundReport(const std::array<double, CCI_FootBotMotorGroundSensor::kNumSensors>& values,
                             std::vector<Frame>& out) {
  EncodeGroups(kMotorGround, values, out);
}

Frame EncodeOdometryReport(const CCI_DifferentialSteeringSensor::Reading& r) {
  Frame f;
  f.id = kWheelsOdometry;
  f.dlc = 8;
  Put16(f, 0, static_cast<std::uint16_t>(ToFixed(r.velocity_left_cm_s, 0.01)));
  Put16(f, 2, static_cast<std::uint16_t>(ToFixed(r.velocity_right_cm_s, 0.01)));
  Put16(f, 4, static_cast<std::uint16_t>(ToFixed(r.distance_left_cm, 0.001)));
  Put16(f, 6, static_cast<std::uint16_t>(ToFixed(r.distance_right_cm, 0.001)));
  return f;
}

Frame EncodeBatteryReport(const CCI_BatterySensor::Reading& r) {
  Frame f;
  f.id = kBattery;
  f.dlc = 4;
  Put16(f, 0, ToFraction(r.available_charge));
  const double t = r.time_left_s;
  Put16(f, 2, t < 0 || std::isnan(t) ? 0xffff : static_cast<std::uint16_t>(std::min(t, 65534.0)));
  return f;
}

bool Decode(const Frame& f, OpenSensor<CCI_FootBotProximitySensor>& s) {
  return DecodeGroups(kProximity, f, s.Set(), "proximity");
}
bool Decode(const Frame& f, OpenSensor<CCI_FootBotLightSensor>& s) { return DecodeGroups(kLight, f, s.Set(), "light"); }
bool Decode(const Frame& f, OpenSensor<CCI_FootBotMotorGroundSensor>& s) {
  return DecodeGroups(kMotorGround, f, s.Set(), "motor ground");
}

bool Decode(const Frame& f, OpenSensor<CCI_DifferentialSteeringSensor>& s) {
  if (f.id != kWheelsOdometry) return false;
  ExpectLength(f, 8, "wheels odometry");
  auto& r = s.Set();
  r.velocity_left_cm_s = FromFixed(static_cast<std::int16_t>(Get16(f, 0)), 0.01);
  r.velocity_right_cm_s = FromFixed(static_cast<std::int16_t>(Get16(f, 2)), 0.01);
  r.distance_left_cm = FromFixed(static_cast<std::int16_t>(Get16(f, 4)), 0.001);
  r.distance_right_cm = FromFixed(static_cast<std::int16_t>(Get16(f, 6)), 0.001);
  return true;
}

bool Decode(const Frame& f, OpenSensor<CCI_BatterySensor>& s) {
  if (f.id != kBattery) return false;
  ExpectLength(f, 4, "battery");
  auto& r = s.Set();
  r.available_charge = FromFraction(Get16(f, 0));
  const std::uint16_t t = Get16(f, 2);
  r.time_left_s = t == 0xffff ? -1.0 : static_cast<double>(t);
  return true;
}

bool Decode(const Frame& f, CCI_DifferentialSteeringActuator& wheels) {
  if (f.id != kWheels) return false;
  ExpectLength(f, 4, "wheels");
  wheels.SetLinearVelocity(FromFixed(static_cast<std::int16_t>(Get16(f, 0)), 0.01),
                           FromFixed(static_cast<std::int16_t>(Get16(f, 2)), 0.01));
  return true;
}

bool Decode(const Frame& f, CCI_LEDsActuator& leds) {
  if (f.id != kLEDs) return false;
  if (f.dlc != 4 && f.dlc != 7) ExpectLength(f, 7, "LEDs");
  const std::size_t first = f.data[0];
  const std::size_t n = (f.dlc - 1u) / 3u;
  for (std::size_t k = 0; k < n; ++k)
    if (first + k < leds.NumLEDs())
      leds.SetSingleColor(first + k, Color{f.data[1 + 3 * k], f.data[2 + 3 * k], f.data[3 + 3 * k]});
  return true;
}

bool Decode(const Frame& f, CCI_FootBotBeaconActuator& beacon) {
  if (f.id != kBeacon) return false;
  ExpectLength(f, 3, "beacon");
  beacon.SetColor(Color{f.data[0], f.data[1], f.data[2]});
  return true;
}

}  // namespace swarmanoid::hil::can
