// libFuzzer target: the hardware-in-the-loop protocol decoder (common/hil/), as a robot or a
// simulator would meet a hostile or broken peer.
//
// The first byte picks what the rest is:
//   0  a byte stream from the peer, through a real socket (socketpair): frames are received and
//      checked (Channel::Expect) and their payload decoded as the message the header names,
//      until the stream ends;
//   1  one message payload, decoded as every message type;
//   2  one device block: a codec index byte, then the block, decoded by that codec;
//   3  CAN frames of 11 bytes (id u16, dlc u8, 8 data bytes) offered to every decoder.
// A HilError (an InputError) is the expected answer to bad bytes; any other exception or a
// sanitizer report is a bug.
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "common/robots/footbot/footbot_can_frames.h"
#include "common/hil/channel.h"
#include "common/hil/device_codec.h"
#include "common/hil/protocol.h"
#include "common/robots/footbot/footbot_hil.h"
#include "tests/fuzz/fuzz_options.h"

namespace {

using namespace swarmanoid;
using namespace swarmanoid::hil;

template <typename F>
void Expect(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

void DecodeAs(std::uint16_t type, const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size, "fuzzed payload");
  switch (static_cast<MessageType>(type)) {
    case MessageType::kHello: (void)DecodeHello(in); break;
    case MessageType::kWelcome: (void)DecodeWelcome(in); break;
    case MessageType::kSensors: (void)DecodeSensors(in); break;
    case MessageType::kActuators: (void)DecodeActuators(in); break;
    case MessageType::kBye: (void)DecodeBye(in); break;
    case MessageType::kError: (void)DecodeError(in); break;
  }
}

void Payload(const std::uint8_t* data, std::size_t size) {
  for (MessageType t : {MessageType::kHello, MessageType::kWelcome, MessageType::kSensors,
                        MessageType::kActuators, MessageType::kBye, MessageType::kError})
    Expect([&] { DecodeAs(static_cast<std::uint16_t>(t), data, size); });
  // The header decoder on whatever 12 bytes there are.
  if (size >= kHeaderSize) (void)DecodeHeader(data);
}

void Stream(const std::uint8_t* data, std::size_t size) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) return;
  // The whole stream is written before reading (inputs are far smaller than a socket buffer),
  // then the writer closes: the reader sees the bytes, then the end of the stream.
  std::size_t sent = 0;
  while (sent < size) {
    const ssize_t n = ::send(fds[1], data + sent, size - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fds[1], SHUT_WR);
  Channel channel(fds[0], "fuzzed peer");
  for (int i = 0; i < 64; ++i) {
    bool more = true;
    Expect([&] {
      more = false;
      Frame f = channel.Receive(1.0, "a fuzzed frame");
      more = true;
      Expect([&] { DecodeAs(f.type, f.payload.data(), f.payload.size()); });
    });
    if (!more) break;
  }
  ::close(fds[1]);
  // Expect on a fresh stream of the same bytes: the version, Error and type checks (which answer
  // the peer with an Error frame through the half-closed socket).
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) return;
  sent = 0;
  while (sent < size) {
    const ssize_t n = ::send(fds[1], data + sent, size - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fds[1], SHUT_WR);
  Channel second(fds[0], "fuzzed peer");
  Expect([&] { (void)second.Expect(MessageType::kSensors, 1.0, "the Sensors of tick 1", true); });
  ::close(fds[1]);
}

void Device(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  const auto& sensors = SensorCodecs();
  const auto& actuators = ActuatorCodecs();
  const std::size_t pick = data[0] % (sensors.size() + actuators.size());
  ByteReader in(data + 1, size - 1, "fuzzed device block");
  if (pick < sensors.size()) {
    auto device = sensors[pick].make();
    Expect([&] { sensors[pick].decode(in, *device); });
  } else {
    const ActuatorCodec& codec = actuators[pick - sensors.size()];
    auto device = codec.make();
    Expect([&] { codec.decode(in, *device); });
    // What was decoded must encode again (the simulator echoes actuator states in Welcome).
    ByteWriter out;
    codec.encode(*device, out);
  }
}

void Can(const std::uint8_t* data, std::size_t size) {
  OpenSensor<CCI_FootBotProximitySensor> proximity;
  OpenSensor<CCI_FootBotLightSensor> light;
  OpenSensor<CCI_FootBotMotorGroundSensor> ground;
  OpenSensor<CCI_DifferentialSteeringSensor> odometry;
  OpenSensor<CCI_BatterySensor> battery;
  CCI_DifferentialSteeringActuator wheels;
  CCI_LEDsActuator leds;
  CCI_FootBotBeaconActuator beacon;
  for (std::size_t at = 0; at + 11 <= size; at += 11) {
    can::Frame f;
    f.id = static_cast<std::uint32_t>(data[at] | (data[at + 1] << 8)) & 0x7ff;
    f.dlc = data[at + 2];
    std::memcpy(f.data.data(), data + at + 3, 8);
    Expect([&] { (void)can::Decode(f, proximity); });
    Expect([&] { (void)can::Decode(f, light); });
    Expect([&] { (void)can::Decode(f, ground); });
    Expect([&] { (void)can::Decode(f, odometry); });
    Expect([&] { (void)can::Decode(f, battery); });
    Expect([&] { (void)can::Decode(f, static_cast<CCI_DifferentialSteeringActuator&>(wheels)); });
    Expect([&] { (void)can::Decode(f, static_cast<CCI_LEDsActuator&>(leds)); });
    Expect([&] { (void)can::Decode(f, static_cast<CCI_FootBotBeaconActuator&>(beacon)); });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  switch (data[0] % 4) {
    case 0: Stream(data + 1, size - 1); break;
    case 1: Payload(data + 1, size - 1); break;
    case 2: Device(data + 1, size - 1); break;
    case 3: Can(data + 1, size - 1); break;
  }
  return 0;
}
