#include "common/hil/device_codec.h"

#include <typeinfo>

// Every robot's device table and HIL codecs (generated from cmake/robots.cmake).
#include "swarmanoid_robots.h"

namespace swarmanoid::hil {
namespace {

// The codec's own device type, or a LogicError: a codec is only ever handed the device its
// table row names, so a mismatch is our bug.
template <typename T, typename Base>
T& As(Base& device) {
  auto* typed = dynamic_cast<T*>(&device);
  if (!typed)
    throw LogicError(std::string("the HIL codec of ") + typeid(T).name() + " was given a device of type " +
                     typeid(device).name());
  return *typed;
}

template <typename I>
concept HasCodec = requires { HilCodec<I>::kCode; };

template <typename I>
void AddSensor(std::vector<SensorCodec>& codecs, std::string_view name) {
  if constexpr (HasCodec<I>) {
    for (const SensorCodec& c : codecs)
      if (c.name == name) {
        if (c.code != HilCodec<I>::kCode)
          throw LogicError("two robots' sensors <" + std::string(name) + "> have different HIL codecs");
        return;
      }
    codecs.push_back({name, HilCodec<I>::kCode,
                      [](const CCI_Sensor& s, ByteWriter& out) { HilCodec<I>::Encode(As<const I>(s), out); },
                      [](ByteReader& in, CCI_Sensor& s) { HilCodec<I>::Decode(in, As<OpenSensor<I>>(s)); },
                      []() -> std::unique_ptr<CCI_Sensor> { return std::make_unique<OpenSensor<I>>(); }});
  }
}

template <typename I>
void AddActuator(std::vector<ActuatorCodec>& codecs, std::string_view name) {
  if constexpr (HasCodec<I>) {
    for (const ActuatorCodec& c : codecs)
      if (c.name == name) {
        if (c.code != HilCodec<I>::kCode)
          throw LogicError("two robots' actuators <" + std::string(name) + "> have different HIL codecs");
        return;
      }
    codecs.push_back({name, HilCodec<I>::kCode,
                      [](const CCI_Actuator& a, ByteWriter& out) { HilCodec<I>::Encode(As<const I>(a), out); },
                      [](ByteReader& in, CCI_Actuator& a) { HilCodec<I>::Decode(in, As<I>(a)); },
                      []() -> std::unique_ptr<CCI_Actuator> { return std::make_unique<I>(); }});
  }
}

// Codes are the wire's names for devices: no two devices may share one.
template <typename Codec>
void CheckCodes(const std::vector<Codec>& codecs) {
  for (std::size_t i = 0; i < codecs.size(); ++i)
    for (std::size_t j = i + 1; j < codecs.size(); ++j)
      if (codecs[i].code == codecs[j].code)
        throw LogicError("the HIL codecs of <" + std::string(codecs[i].name) + "> and <" + std::string(codecs[j].name) +
                         "> share the code " + std::to_string(static_cast<unsigned>(codecs[i].code)));
}

#define SWARMANOID_HIL_SENSOR_(id, name, type, member) AddSensor<type>(codecs, name);
#define SWARMANOID_HIL_ACTUATOR_(id, name, type, member) AddActuator<type>(codecs, name);

}  // namespace

const std::vector<SensorCodec>& SensorCodecs() {
  static const std::vector<SensorCodec> codecs = [] {
    std::vector<SensorCodec> codecs;
    SWARMANOID_FOR_EACH_ROBOT_DEVICES(SWARMANOID_HIL_SENSOR_, SWARMANOID_DEVICE_IGNORE_)
    CheckCodes(codecs);
    return codecs;
  }();
  return codecs;
}

const std::vector<ActuatorCodec>& ActuatorCodecs() {
  static const std::vector<ActuatorCodec> codecs = [] {
    std::vector<ActuatorCodec> codecs;
    SWARMANOID_FOR_EACH_ROBOT_DEVICES(SWARMANOID_DEVICE_IGNORE_, SWARMANOID_HIL_ACTUATOR_)
    CheckCodes(codecs);
    return codecs;
  }();
  return codecs;
}

const SensorCodec* FindSensorCodec(std::string_view name) {
  for (const auto& c : SensorCodecs())
    if (c.name == name) return &c;
  return nullptr;
}

const ActuatorCodec* FindActuatorCodec(std::string_view name) {
  for (const auto& c : ActuatorCodecs())
    if (c.name == name) return &c;
  return nullptr;
}

std::string SensorCodecNames() {
  std::string s;
  for (const auto& c : SensorCodecs()) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

std::string ActuatorCodecNames() {
  std::string s;
  for (const auto& c : ActuatorCodecs()) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

// ---- The shared devices' codecs ----

void EncodeColor(const Color& c, ByteWriter& out) {
  out.U8(c.r);
  out.U8(c.g);
  out.U8(c.b);
}

Color DecodeColor(ByteReader& in) {
  Color c;
  c.r = in.U8();
  c.g = in.U8();
  c.b = in.U8();
  return c;
}

void HilCodec<CCI_DifferentialSteeringSensor>::Encode(const CCI_DifferentialSteeringSensor& s, ByteWriter& out) {
  const auto& r = s.GetReading();
  for (double v : {r.velocity_left_cm_s, r.velocity_right_cm_s, r.distance_left_cm, r.distance_right_cm,
                   r.axle_length_cm})
    out.F64(v);
}
void HilCodec<CCI_DifferentialSteeringSensor>::Decode(ByteReader& in, OpenSensor<CCI_DifferentialSteeringSensor>& s) {
  auto& r = s.Set();
  r.velocity_left_cm_s = in.F64();
  r.velocity_right_cm_s = in.F64();
  r.distance_left_cm = in.F64();
  r.distance_right_cm = in.F64();
  r.axle_length_cm = in.F64();
}

void HilCodec<CCI_BatterySensor>::Encode(const CCI_BatterySensor& s, ByteWriter& out) {
  const auto& r = s.GetReading();
  out.F64(r.available_charge);
  out.F64(r.time_left_s);
}
void HilCodec<CCI_BatterySensor>::Decode(ByteReader& in, OpenSensor<CCI_BatterySensor>& s) {
  auto& r = s.Set();
  r.available_charge = in.F64();
  r.time_left_s = in.F64();
}

void HilCodec<CCI_PositioningSensor>::Encode(const CCI_PositioningSensor& s, ByteWriter& out) {
  const auto& r = s.GetReading();
  for (double v : {r.position_m.x(), r.position_m.y(), r.position_m.z(), r.orientation.w(), r.orientation.x(),
                   r.orientation.y(), r.orientation.z()})
    out.F64(v);
}
void HilCodec<CCI_PositioningSensor>::Decode(ByteReader& in, OpenSensor<CCI_PositioningSensor>& s) {
  auto& r = s.Set();
  double v[7];
  for (double& x : v) x = in.F64();
  r.position_m = math::Vector3(v[0], v[1], v[2]);
  r.orientation = math::Quaternion(v[3], v[4], v[5], v[6]);
}

void HilCodec<CCI_DifferentialSteeringActuator>::Encode(const CCI_DifferentialSteeringActuator& w, ByteWriter& out) {
  out.F64(w.LeftVelocity());
  out.F64(w.RightVelocity());
}
void HilCodec<CCI_DifferentialSteeringActuator>::Decode(ByteReader& in, CCI_DifferentialSteeringActuator& w) {
  const double left = in.F64();
  w.SetLinearVelocity(left, in.F64());
}

void HilCodec<CCI_LEDsActuator>::Encode(const CCI_LEDsActuator& leds, ByteWriter& out) {
  out.U32(static_cast<std::uint32_t>(leds.NumLEDs()));
  for (const Color& c : leds.Colors()) EncodeColor(c, out);
}
void HilCodec<CCI_LEDsActuator>::Decode(ByteReader& in, CCI_LEDsActuator& leds) {
  const std::uint32_t count = in.U32();
  if (count > in.Remaining() / 3)
    in.Fail(std::to_string(count) + " LED colours announced, " + std::to_string(in.Remaining()) + " bytes left");
  if (leds.NumLEDs() == 0 && count != 0) leds.Resize(count);
  if (leds.NumLEDs() != count)
    in.Fail("leds: " + std::to_string(count) + " colours for a ring of " + std::to_string(leds.NumLEDs()) + " LEDs");
  for (std::uint32_t i = 0; i < count; ++i) leds.SetSingleColor(i, DecodeColor(in));
}

}  // namespace swarmanoid::hil
