// The HIL wire and its device codecs on hand-made values: exact round trips (the robot must
// compute with the simulator's very numbers), and clear errors on malformed input.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <limits>

#include "common/hil/channel.h"
#include "common/hil/device_codec.h"
#include "common/hil/protocol.h"
#include "common/robots/footbot/footbot_hil.h"

using namespace swarmanoid;
using namespace swarmanoid::hil;
using Catch::Matchers::ContainsSubstring;

namespace {

std::string ErrorOf(auto&& f) {
  try {
    f();
  } catch (const HilError& e) {
    return e.what();
  }
  FAIL("expected a HilError");
  return "";
}

}  // namespace

TEST_CASE("hil wire: doubles cross as their exact bits, integers little-endian", "[hil][wire]") {
  ByteWriter w;
  const double values[] = {0.1, -0.0, 1e-310, std::numeric_limits<double>::infinity(),
                           std::bit_cast<double>(0x7ff8dead0000beefull), 1.0 / 3.0};
  for (double v : values) w.F64(v);
  w.U16(0x1234);
  w.U32(0xa1b2c3d4);
  w.U64(0x0102030405060708ull);
  w.String("fb0");
  w.Bool(true);
  // Little-endian whatever the machine: the first F64 is 0.1 = 0x3fb999999999999a.
  CHECK(w.Buffer()[0] == 0x9a);
  CHECK(w.Buffer()[7] == 0x3f);

  ByteReader r(w.Buffer(), "test");
  for (double v : values) CHECK(std::bit_cast<std::uint64_t>(r.F64()) == std::bit_cast<std::uint64_t>(v));
  CHECK(r.U16() == 0x1234);
  CHECK(r.U32() == 0xa1b2c3d4);
  CHECK(r.U64() == 0x0102030405060708ull);
  CHECK(r.String() == "fb0");
  CHECK(r.Bool());
  CHECK(r.AtEnd());
  r.ExpectEnd();
}

TEST_CASE("hil wire: running past the end, extra bytes and bad booleans are faults", "[hil][wire]") {
  ByteWriter w;
  w.U32(100);  // a string of 100 bytes announced, none follow
  ByteReader r(w.Buffer(), "Hello from robot fb0");
  CHECK_THAT(ErrorOf([&] { r.String(); }),
             ContainsSubstring("malformed Hello from robot fb0: needs 100 more byte(s) at offset 4, has 0"));
  ByteWriter extra;
  extra.U16(1);
  extra.U8(7);
  ByteReader e(extra.Buffer(), "Bye");
  e.U16();
  CHECK_THAT(ErrorOf([&] { e.ExpectEnd(); }), ContainsSubstring("malformed Bye: 1 unexpected byte(s) at the end"));
  ByteWriter b;
  b.U8(2);
  ByteReader br(b.Buffer(), "flag");
  CHECK_THAT(ErrorOf([&] { br.Bool(); }), ContainsSubstring("expected a boolean (0 or 1), found 2"));
}

TEST_CASE("hil protocol: the header is 12 bytes, magic SWHL first", "[hil][protocol]") {
  FrameHeader h;
  h.type = static_cast<std::uint16_t>(MessageType::kActuators);
  h.length = 513;
  std::uint8_t raw[kHeaderSize];
  EncodeHeader(h, raw);
  CHECK(std::string(reinterpret_cast<char*>(raw), 4) == "SWHL");
  CHECK(raw[4] == kProtocolVersion);
  CHECK(raw[6] == 4);
  CHECK(raw[8] == 1);
  CHECK(raw[9] == 2);
  const FrameHeader back = DecodeHeader(raw);
  CHECK(back.magic == kMagic);
  CHECK(back.version == kProtocolVersion);
  CHECK(back.type == h.type);
  CHECK(back.length == 513);
  CHECK(std::string(MessageName(MessageType::kError)) == "Error");
  CHECK(std::string(MessageName(77)) == "an unknown message");
}

TEST_CASE("hil protocol: every message survives a round trip", "[hil][protocol]") {
  Hello hello{"foot-bot", "fb3", "footbot_diffusion_controller", {{1, "footbot_proximity"}}, {{101, "differential_steering"}, {102, "leds"}}};
  ByteWriter w;
  Encode(hello, w);
  ByteReader r(w.Buffer(), "Hello");
  const Hello h = DecodeHello(r);
  CHECK(h.robot_type == "foot-bot");
  CHECK(h.robot_id == "fb3");
  CHECK(h.controller == "footbot_diffusion_controller");
  CHECK(h.sensors == hello.sensors);
  CHECK(h.actuators == hello.actuators);
  CHECK(DeviceList(h.actuators) == "differential_steering, leds");

  Welcome welcome{"fb3", 0xfedcba9876543210ull, 12.5, 0, {{101, {1, 2, 3}}}};
  w.Clear();
  Encode(welcome, w);
  ByteReader wr(w.Buffer(), "Welcome");
  const Welcome we = DecodeWelcome(wr);
  CHECK(we.seed == 0xfedcba9876543210ull);
  CHECK(we.ticks_per_second == 12.5);
  REQUIRE(we.actuators.size() == 1);
  CHECK(we.actuators[0].bytes == std::vector<std::uint8_t>{1, 2, 3});

  ActuatorsMessage a;
  a.tick = 42;
  a.actuators = {{101, {9, 9}}};
  a.state_changes = {{42, "walk", "straight", "turn", "obstacle"}};
  w.Clear();
  Encode(a, w);
  ByteReader ar(w.Buffer(), "Actuators");
  const ActuatorsMessage ab = DecodeActuators(ar);
  CHECK(ab.tick == 42);
  REQUIRE(ab.state_changes.size() == 1);
  CHECK(ab.state_changes[0].label == "obstacle");
  CHECK(ab.state_changes[0].to == "turn");

  w.Clear();
  Encode(Bye{Bye::Reason::kStopped, "bye"}, w);
  ByteReader byr(w.Buffer(), "Bye");
  const Bye bye = DecodeBye(byr);
  CHECK(bye.reason == Bye::Reason::kStopped);
  CHECK(bye.text == "bye");
}

TEST_CASE("hil protocol: a state-change count beyond the message is refused, not allocated", "[hil][protocol]") {
  ByteWriter w;
  w.U64(1);
  w.U16(0);
  w.U32(0xffffffff);
  ByteReader r(w.Buffer(), "Actuators");
  CHECK_THAT(ErrorOf([&] { DecodeActuators(r); }), ContainsSubstring("4294967295 state changes announced in 0 bytes"));
}

TEST_CASE("hil endpoints: ports, IPv4 hosts and Unix paths; anything else is a clear error", "[hil][protocol]") {
  CHECK(Endpoint::Parse("5000").ToString() == "127.0.0.1:5000");
  CHECK(Endpoint::Parse("localhost:6000").ToString() == "127.0.0.1:6000");
  CHECK(Endpoint::Parse("10.0.0.2:7").ToString() == "10.0.0.2:7");
  CHECK(Endpoint::Parse("unix:/tmp/fb0").kind == Endpoint::Kind::kUnix);
  CHECK(Endpoint::Parse("/tmp/fb0").ToString() == "unix:/tmp/fb0");
  CHECK_THAT(ErrorOf([] { Endpoint::Parse("70000"); }), ContainsSubstring("expected PORT, HOST:PORT (port 0 to 65535)"));
  CHECK_THAT(ErrorOf([] { Endpoint::Parse("robot.lab:5000"); }),
             ContainsSubstring("expected a numeric IPv4 address (or localhost) before ':', found 'robot.lab'"));
  CHECK_THAT(ErrorOf([] { Endpoint::Parse("unix:"); }), ContainsSubstring("expected a socket path after unix:"));
}

TEST_CASE("hil codecs: the proximity readings reach the robot's device bit for bit", "[hil][codec]") {
  // A simulated ring (any implementation of the interface will do: here the robot's class).
  OpenSensor<CCI_FootBotProximitySensor> simulated;
  for (std::size_t i = 0; i < 24; ++i) simulated.Set()[i].value = 1.0 / (3.0 + static_cast<double>(i));
  const SensorCodec* codec = FindSensorCodec("footbot_proximity");
  REQUIRE(codec != nullptr);
  ByteWriter w;
  codec->encode(simulated, w);
  CHECK(w.Size() == 24 * 16);
  auto robot = codec->make();
  ByteReader r(w.Buffer(), "proximity");
  codec->decode(r, *robot);
  r.ExpectEnd();
  const auto& readings = dynamic_cast<CCI_FootBotProximitySensor&>(*robot).GetReadings();
  for (std::size_t i = 0; i < 24; ++i) {
    CHECK(std::bit_cast<std::uint64_t>(readings[i].value) == std::bit_cast<std::uint64_t>(simulated.GetReadings()[i].value));
    CHECK(readings[i].angle.Value() == simulated.GetReadings()[i].angle.Value());
  }
  // A short block is a fault naming the device.
  ByteWriter short_block;
  short_block.F64(0.5);
  ByteReader sr(short_block.Buffer(), "footbot_proximity readings of tick 7");
  CHECK_THAT(ErrorOf([&] { codec->decode(sr, *robot); }), ContainsSubstring("malformed footbot_proximity readings of tick 7"));
}

TEST_CASE("hil codecs: every sensor round-trips", "[hil][codec]") {
  for (const SensorCodec& codec : SensorCodecs()) {
    INFO(codec.name);
    auto a = codec.make();
    auto b = codec.make();
    // Fill device a with distinct values through its own codec: decode a counting pattern.
    ByteWriter pattern;
    for (int i = 0; i < 200; ++i) pattern.F64(0.25 + i);
    ByteReader pr(pattern.Buffer(), "pattern");
    codec.decode(pr, *a);
    ByteWriter wa, wb;
    codec.encode(*a, wa);
    ByteReader r(wa.Buffer(), "block");
    codec.decode(r, *b);
    r.ExpectEnd();
    codec.encode(*b, wb);
    CHECK(wa.Buffer() == wb.Buffer());
    CHECK(wa.Size() > 0);
  }
}

TEST_CASE("hil codecs: actuators round-trip, and an LED ring of another size is refused", "[hil][codec]") {
  const ActuatorCodec* wheels = FindActuatorCodec("differential_steering");
  const ActuatorCodec* leds = FindActuatorCodec("leds");
  const ActuatorCodec* beacon = FindActuatorCodec("footbot_beacon");
  REQUIRE(wheels);
  REQUIRE(leds);
  REQUIRE(beacon);
  CHECK(FindActuatorCodec("footbot_gripper") == nullptr);
  CHECK_THAT(ActuatorCodecNames(), ContainsSubstring("differential_steering, leds"));

  CCI_DifferentialSteeringActuator robot_wheels, simulated_wheels;
  robot_wheels.SetLinearVelocity(-7.25, 1.0 / 7.0);
  ByteWriter w;
  wheels->encode(robot_wheels, w);
  ByteReader r(w.Buffer(), "wheels");
  wheels->decode(r, simulated_wheels);
  CHECK(simulated_wheels.LeftVelocity() == -7.25);
  CHECK(simulated_wheels.RightVelocity() == 1.0 / 7.0);

  // The simulator's ring (12) sizes the robot's empty one in Welcome.
  CCI_LEDsActuator simulated, robot;
  simulated.Resize(12);
  simulated.SetSingleColor(3, Color::Orange());
  w.Clear();
  leds->encode(simulated, w);
  ByteReader lr(w.Buffer(), "leds");
  leds->decode(lr, robot);
  CHECK(robot.NumLEDs() == 12);
  CHECK(robot.Colors()[3] == Color::Orange());
  // Afterwards the sizes must agree.
  CCI_LEDsActuator eight;
  eight.Resize(8);
  ByteReader lr2(w.Buffer(), "leds commands of tick 5");
  CHECK_THAT(ErrorOf([&] { leds->decode(lr2, eight); }), ContainsSubstring("leds: 12 colours for a ring of 8 LEDs"));

  CCI_FootBotBeaconActuator b1, b2;
  b1.SetColor(Color::Cyan());
  w.Clear();
  beacon->encode(b1, w);
  ByteReader brd(w.Buffer(), "beacon");
  beacon->decode(brd, b2);
  CHECK(b2.GetColor() == Color::Cyan());
}

TEST_CASE("hil codecs: a device of the wrong interface is our bug, not silent garbage", "[hil][codec]") {
  OpenSensor<CCI_BatterySensor> battery;
  ByteWriter w;
  CHECK_THROWS_AS(FindSensorCodec("footbot_proximity")->encode(battery, w), LogicError);
}

TEST_CASE("hil channel: frames over a Unix socket, with an Error readable in any version", "[hil][channel]") {
  const std::string path = "/tmp/swarmanoid_channel_test_" + std::to_string(::getpid());
  Listener listener(Endpoint::Parse("unix:" + path));
  auto client = Connect(Endpoint::Parse("unix:" + path), 5, "the server");
  auto server = listener.Accept(5, "the client", "client");
  ByteWriter w;
  Encode(Bye{Bye::Reason::kFinished, "done"}, w);
  client->Send(MessageType::kBye, w);
  const Frame f = server->Expect(MessageType::kSensors, 5, "Sensors", true);
  CHECK(f.type == static_cast<std::uint16_t>(MessageType::kBye));
  // An Error of version 9 still reads as the peer's text.
  ByteWriter e;
  EncodeError("out of battery", e);
  client->Send(MessageType::kError, e, 9);
  CHECK_THAT(ErrorOf([&] { server->Expect(MessageType::kSensors, 5, "Sensors"); }),
             ContainsSubstring("the client reports: out of battery"));
  // Wrong type: a protocol error, and the sender is told.
  client->Send(MessageType::kHello, w);
  CHECK_THAT(ErrorOf([&] { server->Expect(MessageType::kSensors, 5, "Sensors"); }),
             ContainsSubstring("the client: protocol error: expected Sensors, received Hello"));
  const Frame told = client->Receive(5, "the error");
  CHECK(told.type == static_cast<std::uint16_t>(MessageType::kError));
  client.reset();
  CHECK_THAT(ErrorOf([&] { server->Receive(0.5, "the Actuators of tick 9"); }),
             ContainsSubstring("the client closed the connection while we waited for the Actuators of tick 9"));
}

TEST_CASE("hil channel: a peer that is not speaking the protocol, or says nothing, is a clear error", "[hil][channel]") {
  int fds[2];
  REQUIRE(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) == 0);
  Channel channel(fds[0], "robot fb0 (hil 127.0.0.1:5000)");
  CHECK_THAT(ErrorOf([&] { channel.Receive(0.1, "the Actuators of tick 1"); }),
             ContainsSubstring("robot fb0 (hil 127.0.0.1:5000): no answer within the time-out (0.1 s) while waiting "
                               "for the Actuators of tick 1"));
  const char http[] = "GET / HTTP/1";  // exactly one header's worth
  REQUIRE(::write(fds[1], http, sizeof http - 1) == static_cast<ssize_t>(sizeof http - 1));
  CHECK_THAT(ErrorOf([&] { channel.Receive(1, "Hello"); }),
             ContainsSubstring("robot fb0 (hil 127.0.0.1:5000) is not speaking the swarmanoid HIL protocol (bad magic"));
  // A frame that announces more than the limit.
  FrameHeader huge;
  huge.length = kMaxPayload + 1;
  std::uint8_t raw[kHeaderSize];
  EncodeHeader(huge, raw);
  REQUIRE(::write(fds[1], raw, kHeaderSize) == static_cast<ssize_t>(kHeaderSize));
  CHECK_THAT(ErrorOf([&] { channel.Receive(1, "Hello"); }), ContainsSubstring("announced a message of 16777217 bytes"));
  ::close(fds[1]);
}
