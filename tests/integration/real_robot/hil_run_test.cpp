// Hardware in the loop with the robot runtime built for this machine (no emulator): the same
// trajectory as the in-simulator controller, and every way the link can fail — version mismatch
// on either side, a robot that disconnects or never answers, a simulator that goes away, a
// handshake that does not match, bad command lines. Fake peers speak the protocol through
// common/hil/ so that each fault is produced exactly.
#include <catch2/catch_test_macros.hpp>

#include "common/hil/channel.h"
#include "common/hil/device_codec.h"
#include "common/robots/footbot/footbot_hil.h"
#include "integration/real_robot/hil_support.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::hil;
namespace proto = swarmanoid::hil;

namespace {

std::vector<std::string> SimulatorRun(const fs::path& xml, std::uint64_t ticks, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {SWARMANOID_CLI, "run", xml.string(), "--out", xml.parent_path().string(),
                                   "--ticks", std::to_string(ticks), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// The Hello the monolithic controller's robot sends for kMonolithicController.
proto::Hello MonolithicHello() {
  proto::Hello h;
  h.robot_type = "foot-bot";
  h.controller = "footbot_diffusion_controller";
  h.sensors = {{static_cast<std::uint16_t>(proto::HilCodec<CCI_FootBotProximitySensor>::kCode), "footbot_proximity"}};
  h.actuators = {{static_cast<std::uint16_t>(proto::HilCodec<CCI_DifferentialSteeringActuator>::kCode), "differential_steering"},
                 {static_cast<std::uint16_t>(proto::HilCodec<CCI_LEDsActuator>::kCode), "leds"}};
  return h;
}

void Send(proto::Channel& c, proto::MessageType type, const auto& message, std::uint16_t version = proto::kProtocolVersion) {
  proto::ByteWriter w;
  proto::Encode(message, w);
  c.Send(type, w, version);
}

void CheckHostRobots() {
  for (const char* c : {"footbot_diffusion", "footbot_diffusion_bt"})
    if (!fs::exists(HostRobot(c))) FAIL(HostRobot(c) << " is missing: build the target swarmanoid_host_robots");
}

}  // namespace

TEST_CASE("hil: a robot executable drives fb0 exactly as the in-simulator controller does", "[hil]") {
  CheckHostRobots();
  const TempDir dir("host_same");
  for (const char* which : {"monolithic", "behavior"}) {
    DYNAMIC_SECTION(which << " controller") {
      const bool mono = std::string(which) == "monolithic";
      const std::string controller = mono ? kMonolithicController : kBehaviorController;
      const std::string exe = HostRobot(mono ? "footbot_diffusion" : "footbot_diffusion_bt");
      WriteFile(dir / "ref.xml", HilExperiment(controller, dir / "ref.csv"));
      WriteFile(dir / "hil.xml", HilExperiment(controller, dir / "hil.csv"));
      REQUIRE(RunCli("run " + (dir / "ref.xml").string() + " --out " + (dir / "ref.xml").parent_path().string() + " --ticks 300 --quiet") == 0);
      // TCP for one, a Unix-domain socket for the other.
      const std::string endpoint = mono ? std::to_string(FreeLoopbackPort()) : "unix:" + (dir / "fb0.sock").string();
      const auto r = RunPair(dir, SimulatorRun(dir / "hil.xml", 300, {"--hil", "fb0@" + endpoint}),
                             {exe, "--config", (dir / "hil.xml").string(), "--hil",
                              mono ? "127.0.0.1:" + endpoint : endpoint});
      INFO(r.simulator_output);
      INFO(r.robot_output);
      REQUIRE(r.simulator == 0);
      REQUIRE(r.robot == 0);
      CHECK_THAT(r.robot_output, ContainsSubstring("for 300 ticks"));
      // Every robot's every row, byte for byte: fb0's own, and the others' that it bumps into.
      const std::string ref = ReadFile((dir / "ref.csv").string());
      CHECK(RobotRows(ref, "fb0").size() == 301);
      CHECK(ReadFile((dir / "hil.csv").string()) == ref);
    }
  }
}

TEST_CASE("hil: the comparison is sensitive: another seed gives fb0 another trajectory", "[hil]") {
  CheckHostRobots();
  const TempDir dir("seed");
  WriteFile(dir / "a.xml", HilExperiment(kMonolithicController, dir / "a.csv", 11));
  WriteFile(dir / "b.xml", HilExperiment(kMonolithicController, dir / "b.csv", 11));
  REQUIRE(RunCli("run " + (dir / "a.xml").string() + " --out " + (dir / "a.xml").parent_path().string() + " --ticks 300 --quiet") == 0);
  const std::string port = std::to_string(FreeLoopbackPort());
  // The robot's random stream follows the simulator's seed (--seed 12), the other robots too.
  const auto r = RunPair(dir, SimulatorRun(dir / "b.xml", 300, {"--seed", "12", "--hil", "fb0@" + port}),
                         {HostRobot("footbot_diffusion"), "--config", (dir / "b.xml").string(), "--hil", port});
  INFO(r.simulator_output << r.robot_output);
  REQUIRE(r.simulator == 0);
  REQUIRE(r.robot == 0);
  const auto diff = CompareTrajectories(RobotRows(ReadFile((dir / "a.csv").string()), "fb0"),
                                        RobotRows(ReadFile((dir / "b.csv").string()), "fb0"));
  CHECK(diff.differing_rows > 0);
  CHECK(diff.max_position_m > 0.01);
}

TEST_CASE("hil: an XML hil attribute serves the robot like --hil", "[hil]") {
  CheckHostRobots();
  const TempDir dir("xml_attr");
  const std::string socket = (dir / "fb0.sock").string();
  std::string xml = HilExperiment(kMonolithicController, dir / "hil.csv");
  const std::string from = R"(<foot-bot id="fb0"><body position="0,0,0" orientation="45,0,0"/><controller config="c"/>)";
  REQUIRE(xml.find(from) != std::string::npos);
  xml.replace(xml.find(from), from.size(),
              R"(<foot-bot id="fb0"><body position="0,0,0" orientation="45,0,0"/><controller config="c" hil="unix:)" +
                  socket + R"("/>)");
  WriteFile(dir / "hil.xml", xml);
  WriteFile(dir / "ref.xml", HilExperiment(kMonolithicController, dir / "ref.csv"));
  REQUIRE(RunCli("run " + (dir / "ref.xml").string() + " --out " + (dir / "ref.xml").parent_path().string() + " --ticks 100 --quiet") == 0);
  const auto r = RunPair(dir, SimulatorRun(dir / "hil.xml", 100),
                         {HostRobot("footbot_diffusion"), "--config", (dir / "hil.xml").string(), "--hil", "unix:" + socket});
  INFO(r.simulator_output << r.robot_output);
  REQUIRE(r.simulator == 0);
  REQUIRE(r.robot == 0);
  CHECK(ReadFile((dir / "hil.csv").string()) == ReadFile((dir / "ref.csv").string()));
}

TEST_CASE("hil: the simulator refuses a robot of another protocol version, and says so to it", "[hil]") {
  const TempDir dir("sim_version");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  const int port = FreeLoopbackPort();
  Process simulator(SimulatorRun(dir / "hil.xml", 10, {"--hil", "fb0@" + std::to_string(port)}),
                    (dir / "simulator.log").string());
  auto channel = proto::Connect(proto::Endpoint::Parse(std::to_string(port)), 10, "the simulator");
  Send(*channel, proto::MessageType::kHello, MonolithicHello(), proto::kProtocolVersion + 1);
  // The answer is an Error frame, readable whatever the version.
  const proto::Frame answer = channel->Receive(10, "the answer");
  REQUIRE(answer.type == static_cast<std::uint16_t>(proto::MessageType::kError));
  proto::ByteReader r(answer.payload, "Error");
  CHECK_THAT(proto::DecodeError(r), ContainsSubstring("version mismatch: this side speaks version 1, you speak version 2"));
  REQUIRE(simulator.Wait(20) == 1);
  const std::string out = simulator.Output();
  INFO(out);
  CHECK_THAT(out, ContainsSubstring("HIL protocol version mismatch: robot fb0 (hil 127.0.0.1:" + std::to_string(port) +
                                    ") speaks version 2, this side speaks version 1"));
}

TEST_CASE("hil: the robot refuses a simulator of another protocol version", "[hil]") {
  CheckHostRobots();
  const TempDir dir("robot_version");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  proto::Listener listener(proto::Endpoint::Parse("0"));
  const std::string endpoint = listener.Bound().ToString();
  Process robot({HostRobot("footbot_diffusion"), "--config", (dir / "hil.xml").string(), "--hil", endpoint},
                (dir / "robot.log").string());
  auto channel = listener.Accept(10, "the robot", "robot");
  const proto::Frame hello = channel->Expect(proto::MessageType::kHello, 10, "Hello");
  proto::ByteReader hr(hello.payload, "Hello");
  const proto::Hello h = proto::DecodeHello(hr);
  CHECK(h.controller == "footbot_diffusion_controller");
  CHECK(h.robot_type == "foot-bot");
  proto::Welcome welcome;
  welcome.robot_id = "fb0";
  Send(*channel, proto::MessageType::kWelcome, welcome, 7);
  const proto::Frame answer = channel->Receive(10, "the answer");
  CHECK(answer.type == static_cast<std::uint16_t>(proto::MessageType::kError));
  REQUIRE(robot.Wait(20) == 1);
  const std::string out = robot.Output();
  INFO(out);
  CHECK_THAT(out, ContainsSubstring("HIL protocol version mismatch: the simulator (hil " + endpoint +
                                    ") speaks version 7, this side speaks version 1"));
}

TEST_CASE("hil: a robot that disconnects mid-run stops the simulator, naming the robot and the port", "[hil]") {
  const TempDir dir("disconnect");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  const int port = FreeLoopbackPort();
  Process simulator(SimulatorRun(dir / "hil.xml", 100, {"--hil", "fb0@" + std::to_string(port)}),
                    (dir / "simulator.log").string());
  {
    auto channel = proto::Connect(proto::Endpoint::Parse(std::to_string(port)), 10, "the simulator");
    Send(*channel, proto::MessageType::kHello, MonolithicHello());
    const proto::Frame w = channel->Expect(proto::MessageType::kWelcome, 10, "Welcome");
    proto::ByteReader wr(w.payload, "Welcome");
    const proto::Welcome welcome = proto::DecodeWelcome(wr);
    CHECK(welcome.robot_id == "fb0");
    CHECK(welcome.seed == 11);
    CHECK(welcome.ticks_per_second == 10.0);
    REQUIRE(welcome.actuators.size() == 2);
    // Two ticks answered with the wheels still, then the robot is gone.
    for (std::uint64_t t = 1; t <= 2; ++t) {
      const proto::Frame f = channel->Expect(proto::MessageType::kSensors, 10, "Sensors");
      proto::ByteReader sr(f.payload, "Sensors");
      const proto::SensorsMessage s = proto::DecodeSensors(sr);
      REQUIRE(s.tick == t);
      REQUIRE(s.sensors.size() == 1);
      CHECK(s.sensors[0].bytes.size() == 24 * 16);
      proto::ActuatorsMessage a;
      a.tick = t;
      a.actuators = welcome.actuators;
      Send(*channel, proto::MessageType::kActuators, a);
    }
  }
  REQUIRE(simulator.Wait(20) == 1);
  const std::string out = simulator.Output();
  INFO(out);
  CHECK_THAT(out, ContainsSubstring("tick 3, robot fb0 (controller 'c'), control step: robot fb0 (hil 127.0.0.1:" +
                                    std::to_string(port) +
                                    ") closed the connection while we waited for the Actuators of tick 3"));
}

TEST_CASE("hil: a robot that does not answer times out with a clear error", "[hil]") {
  const TempDir dir("timeout");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  const int port = FreeLoopbackPort();
  Process simulator(SimulatorRun(dir / "hil.xml", 100, {"--hil", "fb0@" + std::to_string(port), "--hil-timeout", "0.5"}),
                    (dir / "simulator.log").string());
  auto channel = proto::Connect(proto::Endpoint::Parse(std::to_string(port)), 10, "the simulator");
  Send(*channel, proto::MessageType::kHello, MonolithicHello());
  channel->Expect(proto::MessageType::kWelcome, 10, "Welcome");
  // ... and never answers the Sensors of tick 1.
  REQUIRE(simulator.Wait(20) == 1);
  const std::string out = simulator.Output();
  INFO(out);
  CHECK_THAT(out, ContainsSubstring("robot fb0 (hil 127.0.0.1:" + std::to_string(port) +
                                    "): no answer within the time-out (0.5 s) while waiting for the Actuators of tick 1"));
}

TEST_CASE("hil: no robot connecting is a clear error before the first tick", "[hil]") {
  const TempDir dir("nobody");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  const int port = FreeLoopbackPort();
  std::string out;
  CHECK(RunCli("run " + (dir / "hil.xml").string() + " --out " + (dir / "hil.xml").parent_path().string() + " --ticks 10 --hil fb0@" + std::to_string(port) +
                   " --hil-timeout 0.3",
               &out) == 1);
  CHECK_THAT(out, ContainsSubstring("no controller for robot fb0 connected to 127.0.0.1:" + std::to_string(port) +
                                    " within 0.3 s (start it with --hil 127.0.0.1:" + std::to_string(port) + ")"));
}

TEST_CASE("hil: the robot stops with a message when the simulator goes away, and cleanly at its Bye", "[hil]") {
  CheckHostRobots();
  const TempDir dir("sim_gone");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  for (const bool bye : {false, true}) {
    DYNAMIC_SECTION((bye ? "with Bye" : "without Bye")) {
      proto::Listener listener(proto::Endpoint::Parse("0"));
      const std::string endpoint = listener.Bound().ToString();
      Process robot({HostRobot("footbot_diffusion"), "--config", (dir / "hil.xml").string(), "--hil", endpoint},
                    (dir / "robot.log").string());
      auto channel = listener.Accept(10, "the robot", "robot");
      channel->Expect(proto::MessageType::kHello, 10, "Hello");
      // The simulator's state of the actuators: wheels still, a ring of 12 black LEDs.
      proto::Welcome welcome;
      welcome.robot_id = "fb0";
      welcome.seed = 11;
      CCI_DifferentialSteeringActuator wheels;
      CCI_LEDsActuator leds;
      leds.Resize(12);
      for (const auto* name : {"differential_steering", "leds"}) {
        proto::ByteWriter block;
        const auto* codec = proto::FindActuatorCodec(name);
        codec->encode(std::string(name) == "leds" ? static_cast<const CCI_Actuator&>(leds) : wheels, block);
        welcome.actuators.push_back({static_cast<std::uint16_t>(codec->code), block.Buffer()});
      }
      Send(*channel, proto::MessageType::kWelcome, welcome);
      // One tick with an obstacle dead ahead (sensors 0 and 23 high): the controller turns.
      OpenSensor<CCI_FootBotProximitySensor> proximity;
      proximity.Set()[0].value = 0.9;
      proximity.Set()[23].value = 0.9;
      proto::SensorsMessage s;
      s.tick = 1;
      proto::ByteWriter block;
      proto::FindSensorCodec("footbot_proximity")->encode(proximity, block);
      s.sensors.push_back({static_cast<std::uint16_t>(proto::HilCodec<CCI_FootBotProximitySensor>::kCode), block.Buffer()});
      Send(*channel, proto::MessageType::kSensors, s);
      const proto::Frame f = channel->Expect(proto::MessageType::kActuators, 10, "Actuators");
      proto::ByteReader ar(f.payload, "Actuators");
      const proto::ActuatorsMessage a = proto::DecodeActuators(ar);
      REQUIRE(a.tick == 1);
      REQUIRE(a.actuators.size() == 2);
      proto::ByteReader wr(a.actuators[0].bytes, "wheels");
      proto::FindActuatorCodec("differential_steering")->decode(wr, wheels);
      CHECK(wheels.LeftVelocity() == -wheels.RightVelocity());  // turning in place
      CHECK(std::abs(wheels.LeftVelocity()) == 10.0);
      proto::ByteReader lr(a.actuators[1].bytes, "leds");
      proto::FindActuatorCodec("leds")->decode(lr, leds);
      CHECK(leds.Colors()[5] == Color::Red());
      if (bye) Send(*channel, proto::MessageType::kBye, proto::Bye{proto::Bye::Reason::kFinished, "done here"});
      channel.reset();
      const int status = robot.Wait(20);
      const std::string out = robot.Output();
      INFO(out);
      if (bye) {
        CHECK(status == 0);
        CHECK_THAT(out, ContainsSubstring("done here"));
        CHECK_THAT(out, ContainsSubstring("for 1 ticks"));
      } else {
        CHECK(status == 1);
        CHECK_THAT(out, ContainsSubstring("the simulator (hil " + endpoint +
                                          ", robot fb0) closed the connection while we waited for the Sensors of tick 2"));
      }
    }
  }
}

TEST_CASE("hil: a handshake that does not match is refused on both sides", "[hil]") {
  CheckHostRobots();
  const TempDir dir("mismatch");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  const std::string port = std::to_string(FreeLoopbackPort());

  SECTION("other actuators") {
    // The robot's controller block without LEDs.
    WriteFile(dir / "robot.xml", R"(<footbot_diffusion_controller id="c">
  <actuators><differential_steering/></actuators>
  <sensors><footbot_proximity/></sensors>
</footbot_diffusion_controller>
)");
    const auto r = RunPair(dir, SimulatorRun(dir / "hil.xml", 10, {"--hil", "fb0@" + port}),
                           {HostRobot("footbot_diffusion"), "--config", (dir / "robot.xml").string(), "--hil", port});
    INFO(r.simulator_output << r.robot_output);
    CHECK(r.simulator == 1);
    CHECK(r.robot == 1);
    const std::string text = "the robot's controller configures the actuators [differential_steering], the "
                             "experiment's configures [differential_steering, leds]";
    CHECK_THAT(r.simulator_output, ContainsSubstring(text));
    CHECK_THAT(r.robot_output, ContainsSubstring("reports: the simulator refuses: " + text));
  }
  SECTION("another controller") {
    const auto r = RunPair(dir, SimulatorRun(dir / "hil.xml", 10, {"--hil", "fb0@" + port, "--hil-timeout", "2"}),
                           {HostRobot("footbot_diffusion_bt"), "--config", (dir / "hil.xml").string(), "--hil", port});
    INFO(r.simulator_output << r.robot_output);
    // The behavior controller's executable cannot even read a footbot_diffusion_controller block.
    CHECK(r.robot == 1);
    CHECK_THAT(r.robot_output, ContainsSubstring("hil.xml:8: <footbot_diffusion_controller>: this robot executable "
                                                 "runs <footbot_diffusion_bt_controller>, not <footbot_diffusion_controller>"));
    CHECK(r.simulator == 1);
    CHECK_THAT(r.simulator_output, ContainsSubstring("no controller for robot fb0 connected"));
  }
  SECTION("another robot id") {
    const auto r = RunPair(dir, SimulatorRun(dir / "hil.xml", 10, {"--hil", "fb0@" + port}),
                           {HostRobot("footbot_diffusion"), "--config", (dir / "hil.xml").string(), "--hil", port,
                            "--id", "fb3"});
    INFO(r.simulator_output << r.robot_output);
    CHECK(r.simulator == 1);
    CHECK(r.robot == 1);
    CHECK_THAT(r.simulator_output, ContainsSubstring("the robot expects to drive 'fb3', but this port serves 'fb0'"));
  }
}

TEST_CASE("hil: bad --hil arguments and hil attributes are clear errors", "[hil]") {
  const TempDir dir("bad_args");
  WriteFile(dir / "hil.xml", HilExperiment(kMonolithicController, dir / "hil.csv"));
  const std::string run = "run " + (dir / "hil.xml").string() + " --ticks 1 ";
  std::string out;
  CHECK(RunCli(run + "--hil fb0", &out) == 2);
  CHECK_THAT(out, ContainsSubstring("--hil expects ROBOT_ID@PORT"));
  CHECK(RunCli(run + "--hil fb9@5000", &out) == 1);
  CHECK_THAT(out, ContainsSubstring("--hil fb9@5000: the experiment has no robot 'fb9'"));
  CHECK(RunCli(run + "--hil wall_n@5000", &out) == 1);
  CHECK_THAT(out, ContainsSubstring("the experiment has no robot 'wall_n'"));
  CHECK(RunCli(run + "--hil fb0@http:80", &out) == 1);
  CHECK_THAT(out, ContainsSubstring("'http:80': expected a numeric IPv4 address (or localhost) before ':'"));
  CHECK(RunCli(run + "--hil fb0@5000 --hil-timeout 0", &out) == 2);
  CHECK_THAT(out, ContainsSubstring("--hil-timeout expects seconds"));

  std::string xml = HilExperiment(kMonolithicController, dir / "hil.csv");
  const std::string from = R"(<controller config="c"/></foot-bot>)";
  xml.replace(xml.find(from), from.size(), R"(<controller config="c" hil="port9"/></foot-bot>)");
  WriteFile(dir / "attr.xml", xml);
  CHECK(RunCli("run " + (dir / "attr.xml").string() + " --out " + (dir / "attr.xml").parent_path().string() + " --ticks 1", &out) == 1);
  CHECK_THAT(out, ContainsSubstring("attr.xml:21: <controller> attribute 'hil': robot fb0 over HIL: 'port9': expected "
                                    "PORT, HOST:PORT (port 0 to 65535) or unix:PATH"));
}

TEST_CASE("hil: the robot executable's own bad input is a clear error", "[hil]") {
  CheckHostRobots();
  const TempDir dir("robot_input");
  const std::string exe = HostRobot("footbot_diffusion");
  Process none({exe}, (dir / "none.log").string());
  CHECK(none.Wait(10) == 2);
  CHECK_THAT(none.Output(), ContainsSubstring("--config FILE is required"));

  WriteFile(dir / "camera.xml", R"(<footbot_diffusion_controller id="c">
  <actuators><differential_steering/></actuators>
  <sensors><footbot_proximity/><colored_blob_omnidirectional_camera/></sensors>
</footbot_diffusion_controller>
)");
  Process camera({exe, "--config", (dir / "camera.xml").string(), "--hil", "1"}, (dir / "camera.log").string());
  CHECK(camera.Wait(10) == 1);
  CHECK_THAT(camera.Output(), ContainsSubstring("camera.xml:3: <colored_blob_omnidirectional_camera>: the robot runtime "
                                                "has no sensor <colored_blob_omnidirectional_camera> (it has: footbot_proximity"));

  WriteFile(dir / "params.xml", R"(<footbot_diffusion_controller id="c">
  <actuators><differential_steering/></actuators>
  <sensors><footbot_proximity/></sensors>
  <params velocty="5"/>
</footbot_diffusion_controller>
)");
  Process params({exe, "--config", (dir / "params.xml").string(), "--hil", "1"}, (dir / "params.log").string());
  CHECK(params.Wait(10) == 1);
  CHECK_THAT(params.Output(), ContainsSubstring("params.xml:4: <params> attribute 'velocty'"));
  CHECK_THAT(params.Output(), ContainsSubstring("did you mean 'velocity'?"));

  // Two controllers in an experiment file: which one?
  WriteFile(dir / "two.xml", "<swarmanoid-configuration><framework><experiment ticks_per_second=\"10\"/></framework>"
                             "<controllers>\n" + std::string(kMonolithicController) + "\n" +
                                 std::string(kBehaviorController) + "\n</controllers></swarmanoid-configuration>\n");
  Process two({exe, "--config", (dir / "two.xml").string(), "--hil", "1"}, (dir / "two.log").string());
  CHECK(two.Wait(10) == 1);
  CHECK_THAT(two.Output(), ContainsSubstring("defines 2 controllers; pick one with --controller ID (ids: c c)"));
}

TEST_CASE("hil: the CAN transport says clearly when the machine has no SocketCAN", "[hil][can]") {
  CheckHostRobots();
  const TempDir dir("can");
  WriteFile(dir / "robot.xml", R"(<footbot_diffusion_controller id="c">
  <actuators><differential_steering/><leds/></actuators>
  <sensors><footbot_proximity/></sensors>
</footbot_diffusion_controller>
)");
  Process robot({HostRobot("footbot_diffusion"), "--config", (dir / "robot.xml").string(), "--can", "vcan0", "--ticks",
                 "3"},
                (dir / "can.log").string());
  const int status = robot.Wait(10);
  const std::string out = robot.Output();
  INFO(out);
  // This sandbox has no CAN at all (socket(PF_CAN) fails); a machine with CAN but no vcan0 says so.
  CHECK(status == 1);
  const bool no_socketcan = out.find("cannot open a SocketCAN socket") != std::string::npos;
  const bool no_interface = out.find("no CAN interface 'vcan0'") != std::string::npos;
  CHECK((no_socketcan || no_interface));
}

TEST_CASE("hil: every device with a codec crosses the wire from the simulator's own devices", "[hil]") {
  CheckHostRobots();
  const TempDir dir("all_devices");
  // (footbot_motor_ground needs a floor entity: its codec is covered by hil_protocol_test.cpp.)
  // The monolithic controller ignores the extra devices; what matters is that the simulator
  // serves them all (each codec meets the real plugin's interface) and the run stays the same.
  const std::string controller = R"(    <footbot_diffusion_controller id="c" library="libfootbot_diffusion">
      <actuators><differential_steering/><leds/><footbot_beacon/></actuators>
      <sensors><footbot_proximity/><footbot_light/><differential_steering/><battery/><positioning/></sensors>
      <params velocity="10"/>
    </footbot_diffusion_controller>)";
  WriteFile(dir / "ref.xml", HilExperiment(controller, dir / "ref.csv"));
  WriteFile(dir / "hil.xml", HilExperiment(controller, dir / "hil.csv"));
  std::string ref_output;
  REQUIRE(RunCli("run " + (dir / "ref.xml").string() + " --out " + (dir / "ref.xml").parent_path().string() + " --ticks 100 --quiet", &ref_output) == 0);
  const std::string port = std::to_string(FreeLoopbackPort());
  const auto r = RunPair(dir, SimulatorRun(dir / "hil.xml", 100, {"--hil", "fb0@" + port}),
                         {HostRobot("footbot_diffusion"), "--config", (dir / "hil.xml").string(), "--hil", port});
  INFO(ref_output << r.simulator_output << r.robot_output);
  REQUIRE(r.simulator == 0);
  REQUIRE(r.robot == 0);
  CHECK(ReadFile((dir / "hil.csv").string()) == ReadFile((dir / "ref.csv").string()));
}
