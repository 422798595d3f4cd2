#include "common/robots/footbot/footbot_hil.h"

namespace swarmanoid::hil {
namespace {

template <typename Readings>
void EncodeRing(const Readings& readings, ByteWriter& out) {
  for (const auto& r : readings) {
    out.F64(r.value);
    out.F64(r.angle.Value());
  }
}
template <typename Readings>
void DecodeRing(ByteReader& in, Readings& readings) {
  for (auto& r : readings) {
    r.value = in.F64();
    r.angle = math::Radians(in.F64());
  }
}

}  // namespace

void HilCodec<CCI_FootBotProximitySensor>::Encode(const CCI_FootBotProximitySensor& s, ByteWriter& out) {
  EncodeRing(s.GetReadings(), out);
}
void HilCodec<CCI_FootBotProximitySensor>::Decode(ByteReader& in, OpenSensor<CCI_FootBotProximitySensor>& s) {
  DecodeRing(in, s.Set());
}

void HilCodec<CCI_FootBotLightSensor>::Encode(const CCI_FootBotLightSensor& s, ByteWriter& out) {
  EncodeRing(s.GetReadings(), out);
}
void HilCodec<CCI_FootBotLightSensor>::Decode(ByteReader& in, OpenSensor<CCI_FootBotLightSensor>& s) {
  DecodeRing(in, s.Set());
}

void HilCodec<CCI_FootBotMotorGroundSensor>::Encode(const CCI_FootBotMotorGroundSensor& s, ByteWriter& out) {
  for (const auto& r : s.GetReadings()) {
    out.F64(r.value);
    out.F64(r.offset_m.x());
    out.F64(r.offset_m.y());
  }
}
void HilCodec<CCI_FootBotMotorGroundSensor>::Decode(ByteReader& in, OpenSensor<CCI_FootBotMotorGroundSensor>& s) {
  for (auto& r : s.Set()) {
    r.value = in.F64();
    const double x = in.F64();
    r.offset_m = math::Vector2(x, in.F64());
  }
}

void HilCodec<CCI_FootBotBeaconActuator>::Encode(const CCI_FootBotBeaconActuator& beacon, ByteWriter& out) {
  EncodeColor(beacon.GetColor(), out);
}
void HilCodec<CCI_FootBotBeaconActuator>::Decode(ByteReader& in, CCI_FootBotBeaconActuator& beacon) {
  beacon.SetColor(DecodeColor(in));
}

}  // namespace swarmanoid::hil
