// The viewer's server, driven as the page drives it: a real WebSocket client (Boost.Beast) on a
// free port, reading the scene, the frames and the status, sending the page's commands.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <sys/socket.h>
#include <sys/time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <functional>
#include <thread>

#include <utility>  // before Boost 1.74's asio, which uses std::exchange without it

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "integration/harness.h"
#include "simulator/entity.h"
#include "simulator/webview/frames.h"
#include "simulator/webview/inspect.h"
#include "simulator/webview/viewer.h"
#include "simulator/webview/web_server.h"

namespace {

using namespace swarmanoid;
using Catch::Matchers::ContainsSubstring;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace asio = boost::asio;
using tcp = asio::ip::tcp;

void Timeout(tcp::socket& socket, int seconds) {
  timeval tv{seconds, 0};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

struct Message {
  bool binary = false;
  std::string data;
};

// A page, as far as the protocol goes.
class Client {
 public:
  explicit Client(std::uint16_t port, const std::string& origin = "") {
    ws_.next_layer().connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    Timeout(ws_.next_layer(), 20);
    ws_.set_option(websocket::stream_base::decorator([origin](websocket::request_type& r) {
      if (!origin.empty()) r.set(http::field::origin, origin);
    }));
    ws_.handshake("127.0.0.1:" + std::to_string(port), "/ws");
  }
  Message Read() {
    beast::flat_buffer buffer;
    ws_.read(buffer);
    return {ws_.got_binary(), beast::buffers_to_string(buffer.data())};
  }
  // Reads until a message satisfies `want` (at most `limit` messages), and returns it.
  Message Until(const std::function<bool(const Message&)>& want, int limit = 5000) {
    for (int i = 0; i < limit; ++i) {
      Message m = Read();
      if (want(m)) return m;
    }
    FAIL("no such message in " << limit);
    return {};
  }
  Message Text(const std::string& part) {
    return Until([&](const Message& m) { return !m.binary && m.data.find(part) != std::string::npos; });
  }
  void Send(const std::string& text) {
    ws_.text(true);
    ws_.write(asio::buffer(text));
  }

 private:
  asio::io_context ioc_;
  websocket::stream<tcp::socket> ws_{ioc_};
};

std::uint64_t Field(const std::string& json, const std::string& name) {
  const auto at = json.find("\"" + name + "\":");
  REQUIRE(at != std::string::npos);
  return std::stoull(json.substr(at + name.size() + 3));
}

// A status message whose tick is `tick`, paused.
std::function<bool(const Message&)> PausedAt(std::uint64_t tick) {
  return [tick](const Message& m) {
    return !m.binary && m.data.find("\"type\":\"status\"") != std::string::npos &&
           m.data.find("\"running\":false") != std::string::npos && Field(m.data, "tick") == tick;
  };
}

std::string Experiment(const std::string& controllers = "") {
  testing::Experiment e;
  e.framework = R"(<framework><system threads="1"/><experiment length="100000" ticks_per_second="10" random_seed="1"/></framework>)";
  if (!controllers.empty()) e.controllers = controllers;
  e.arena = R"(
    <foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb1"><body position="0.5,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb2"><body position="-0.5,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>
    <box id="b0" size="0.2,0.2,0.2" movable="false"><body position="0,1,0" orientation="0,0,0"/></box>)";
  return e.Text();
}

// A live run served on a free port, in a thread of its own, stopped at the end of the test.
struct LiveRun {
  webview::Server server{{"127.0.0.1", 0, {{"/", "<html>the page</html>"}, {"/viewer.js", "// js"}}}};
  volatile std::sig_atomic_t stop = 0;
  std::thread thread;
  explicit LiveRun(const std::string& xml, bool paused = false, bool inspect_all = false) {
    webview::LiveOptions o;
    if (inspect_all) {
      o.capture_logs = true;
      o.controller_params = webview::ControllerParams(ConfigDocument::Parse(xml, "test.xml"));
    }
    o.load = [xml](std::optional<std::uint64_t> seed) {
      sim::RunOptions r;
      r.seed = seed;
      return testing::Load(xml, r);
    };
    o.start_paused = paused;
    o.speed = 0;  // as fast as possible: the test waits for nothing
    o.stop = &stop;
    thread = std::thread([this, o = std::move(o)]() mutable {
      try {
        auto s = webview::ServeLive(server, std::move(o));
        s->Finish(sim::RunEnd::kInterrupted);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "the live run failed: %s\n", e.what());
      }
    });
  }
  ~LiveRun() {
    stop = 1;
    thread.join();
  }
};

TEST_CASE("a page gets the scene and frames, and steers the run: pause, step, run N, reset", "[webview]") {
  LiveRun run(Experiment(), true);
  Client page(run.server.Port());
  const Message hello = page.Text("\"hello\"");
  CHECK_THAT(hello.data, ContainsSubstring("\"client\":"));
  const Message scene = page.Text("\"scene\"");
  CHECK_THAT(scene.data, ContainsSubstring("\"id\":\"fb1\",\"type\":\"foot-bot\",\"robot\":true"));
  CHECK_THAT(scene.data, ContainsSubstring("\"robots\":3"));
  // The first frame is a keyframe with every entity and the looks they use.
  const Message first = page.Until([](const Message& m) { return m.binary; });
  const auto frame = webview::DecodeFrame(first.data, 4);
  CHECK(frame.key);
  CHECK(frame.entities.size() == 4);
  CHECK(!frame.looks.empty());
  // fb1 at x = 0.5 m, in mm.
  CHECK(std::any_of(frame.entities.begin(), frame.entities.end(), [](const auto& e) { return e.second.x_mm == 500; }));

  page.Until(PausedAt(0));
  page.Send("play");
  page.Until([](const Message& m) { return !m.binary && m.data.find("\"running\":true") != std::string::npos && Field(m.data, "tick") > 0; });
  page.Send("pause");
  const Message paused = page.Until([](const Message& m) {
    return !m.binary && m.data.find("\"status\"") != std::string::npos && m.data.find("\"running\":false") != std::string::npos;
  });
  const std::uint64_t t = Field(paused.data, "tick");
  page.Send("step");
  page.Until(PausedAt(t + 1));
  page.Send("run 5");
  page.Until(PausedAt(t + 6));
  // The frames followed: the newest one is of tick t + 6.
  page.Send("step");
  const Message stepped = page.Until([&](const Message& m) { return m.binary && webview::DecodeFrame(m.data, 4).tick == t + 7; });
  CHECK(!webview::DecodeFrame(stepped.data, 4).key);

  page.Send("reset 7");
  const Message again = page.Text("\"scene\"");
  CHECK_THAT(again.data, ContainsSubstring("\"scene\":2"));
  const Message status = page.Until(PausedAt(0));
  CHECK_THAT(status.data, ContainsSubstring("\"seed\":7"));

  page.Send("run x");
  CHECK_THAT(page.Text("\"refused\"").data, ContainsSubstring("run expects a number of ticks"));
  page.Send("fly");
  CHECK_THAT(page.Text("\"refused\"").data, ContainsSubstring("unknown command 'fly'"));
}

TEST_CASE("one page controls, the others watch and see who controls", "[webview]") {
  LiveRun run(Experiment(), true);
  Client first(run.server.Port());
  first.Text("\"scene\"");
  Client second(run.server.Port());
  second.Text("\"scene\"");
  second.Send("play");
  const Message refused = second.Text("\"refused\"");
  CHECK_THAT(refused.data, ContainsSubstring("only the controlling page steers the run: client 1 (127.0.0.1:"));
  // Watching is inspecting: a watcher may select robots.
  second.Send("select fb1");
  const Message inspect = second.Text("\"inspect\"");
  CHECK_THAT(inspect.data, ContainsSubstring("\"id\":\"fb1\""));
  CHECK_THAT(inspect.data, ContainsSubstring("\"pose\":{\"x\":0.5,\"y\":0,"));
  CHECK_THAT(inspect.data, ContainsSubstring("\"controller\":\"wc\""));
  CHECK_THAT(inspect.data, ContainsSubstring("\"sensors\":[\"footbot_proximity\"]"));
  second.Send("select nobody");
  CHECK_THAT(second.Text("\"inspect_error\"").data, ContainsSubstring("no entity 'nobody' in this run"));
}

TEST_CASE("a move onto another body is refused with the reason; a free spot is taken", "[webview]") {
  LiveRun run(Experiment(), true);
  Client page(run.server.Port());
  page.Until(PausedAt(0));
  page.Send("move fb0 0.45 0");
  CHECK_THAT(page.Text("\"refused\"").data, ContainsSubstring("move refused: 'fb0' at (0.450000, 0.000000) would overlap 'fb1'"));
  page.Send("move fb0 0 1.0");
  CHECK_THAT(page.Text("\"refused\"").data, ContainsSubstring("would overlap 'b0'"));
  page.Send("move fb0 5 0");
  CHECK_THAT(page.Text("\"refused\"").data, ContainsSubstring("would leave the arena"));
  page.Send("move b0 1 1");
  CHECK_THAT(page.Text("\"refused\"").data, ContainsSubstring("'b0' is static"));
  page.Send("move fb0 1 -1 1.5");
  page.Text("\"moved\"");
  page.Send("select fb0");
  CHECK_THAT(page.Text("\"inspect\"").data, ContainsSubstring("\"pose\":{\"x\":1,\"y\":-1,"));
  // A running run is not moved under the engines' feet.
  page.Send("play");
  page.Send("move fb0 1.2 -1");
  CHECK_THAT(page.Text("\"refused\"").data, ContainsSubstring("pause the run before moving anything"));
}

TEST_CASE("a controller that throws pauses the run with its message", "[webview]") {
  const std::string controllers = R"(<controllers>
  <test_throwing_controller id="wc" library="libtest_controllers"><params throw_at="3"/></test_throwing_controller>
</controllers>)";
  LiveRun run(Experiment(controllers), true);
  Client page(run.server.Port());
  page.Until(PausedAt(0));
  page.Send("play");
  const Message error = page.Text("\"type\":\"error\"");
  CHECK_THAT(error.data, ContainsSubstring("boom at tick 3"));
  CHECK_THAT(error.data, ContainsSubstring("fb0"));
  const Message status = page.Until(PausedAt(3));
  CHECK_THAT(status.data, ContainsSubstring("boom at tick 3"));
}

TEST_CASE("the inspector shows a selected robot's readings, actuators, parameters, rays, FSM and log", "[webview]") {
  const std::string controllers = R"(<controllers>
  <test_chatty_controller id="cc" library="libtest_controllers">
    <actuators><differential_steering implementation="default"/><leds implementation="default"/></actuators>
    <sensors><footbot_proximity implementation="default"/><positioning implementation="default"/></sensors>
    <params/>
  </test_chatty_controller>
  <test_wheels_controller id="wc" library="libtest_controllers">
    <actuators><differential_steering implementation="default"/><leds implementation="default"/></actuators>
    <sensors><footbot_proximity implementation="default"/></sensors>
    <params left="3" right="4" color="red"/>
  </test_wheels_controller>
</controllers>)";
  std::string xml = Experiment(controllers);
  // fb0 chats, the others drive.
  xml.replace(xml.find("config=\"wc\""), 11, "config=\"cc\"");
  LiveRun run(xml, true, true);
  Client page(run.server.Port());
  // fb0's index in the scene's list of entities, which frames and FSM messages use.
  const std::string scene = page.Text("\"scene\"").data;
  std::size_t fb0_index = 0;
  for (auto at = scene.find("{\"id\":"); at < scene.find("{\"id\":\"fb0\""); at = scene.find("{\"id\":", at + 1)) ++fb0_index;
  page.Until(PausedAt(0));
  page.Send("run 3");
  // The swarm's FSM states, for every page: fb0 busy since tick 2.
  const Message fsm = page.Until([](const Message& m) {
    return !m.binary && m.data.find("\"type\":\"fsm\"") != std::string::npos && m.data.find("mood:busy\":1") != std::string::npos;
  });
  CHECK_THAT(fsm.data, ContainsSubstring("\"labels\":[\"mood:busy\"]"));
  CHECK_THAT(fsm.data, ContainsSubstring("\"changed\":[" + std::to_string(fb0_index) + ",0]"));
  CHECK_THAT(fsm.data, ContainsSubstring("\"population\":{\"mood:busy\":1}"));
  page.Until(PausedAt(3));
  page.Send("select fb0 fb1");
  const Message fb0 = page.Text("\"id\":\"fb0\"");
  // Every sensor with its readings (nothing is in the proximity sensors' range: all 0).
  CHECK_THAT(fb0.data, ContainsSubstring("\"readings\":[{\"name\":\"footbot_proximity\",\"values\":[0,0,"));
  CHECK_THAT(fb0.data, ContainsSubstring("{\"name\":\"positioning\",\"position\":[0,0,0]}"));
  CHECK_THAT(fb0.data, ContainsSubstring("\"actuator_values\":[{\"name\":\"differential_steering\",\"velocity_cm_s\":[0,0]}"));
  // Its FSM: busy since tick 2; its last transition; the lines it logged.
  CHECK_THAT(fb0.data, ContainsSubstring("\"fsm\":{\"mood\":\"busy\"}"));
  CHECK_THAT(fb0.data, ContainsSubstring("{\"tick\":2,\"machine\":\"mood\",\"from\":\"calm\",\"to\":\"busy\",\"label\":\"flip\"}"));
  CHECK_THAT(fb0.data, ContainsSubstring("\"log\":[\"info: [fb0] step 1\",\"info: [fb0] step 2\",\"info: [fb0] step 3\"]"));
  // The proximity rays drawn in the world, around fb0 at the origin.
  CHECK_THAT(fb0.data, ContainsSubstring("\"overlay\":[{\"kind\":\"ray\",\"a\":["));
  const Message fb1 = page.Text("\"id\":\"fb1\"");
  CHECK_THAT(fb1.data, ContainsSubstring("\"params\":{\"left\":\"3\",\"right\":\"4\",\"color\":\"red\"}"));
  CHECK_THAT(fb1.data, ContainsSubstring("{\"name\":\"differential_steering\",\"velocity_cm_s\":[3,4]}"));
  CHECK_THAT(fb1.data, ContainsSubstring("{\"name\":\"leds\",\"colors\":[\"255:0:0\","));
  CHECK_THAT(fb1.data, ContainsSubstring("\"log\":[]"));
  // Back to calm at tick 4: the population follows.
  page.Send("run 2");
  const Message later = page.Until([](const Message& m) {
    return !m.binary && m.data.find("\"type\":\"fsm\"") != std::string::npos && m.data.find("mood:calm\":1") != std::string::npos;
  });
  CHECK_THAT(later.data, ContainsSubstring("\"population\":{\"mood:calm\":1}"));
}

TEST_CASE("robots count in their FSM's start state from tick 0, before any transition", "[webview]") {
  const std::string controllers = R"(<controllers>
  <test_moody_controller id="wc" library="libtest_controllers"><params busy_at="3"/></test_moody_controller>
</controllers>)";
  LiveRun run(Experiment(controllers), true);
  Client page(run.server.Port());
  // The robots' indices in the scene's list of entities, which FSM messages use.
  const std::string scene = page.Text("\"scene\"").data;
  std::string calm;
  std::size_t index = 0;
  for (auto at = scene.find("{\"id\":"); at != std::string::npos; at = scene.find("{\"id\":", at + 1), ++index)
    if (scene.compare(at, 9, "{\"id\":\"fb") == 0) calm += (calm.empty() ? "" : ",") + std::to_string(index) + ",0";
  // Every robot is calm at tick 0.
  const Message start = page.Text("\"type\":\"fsm\"");
  CHECK_THAT(start.data, ContainsSubstring("\"labels\":[\"mood:calm\"]"));
  CHECK_THAT(start.data, ContainsSubstring("\"changed\":[" + calm + "]"));
  CHECK_THAT(start.data, ContainsSubstring("\"population\":{\"mood:calm\":3}"));
  page.Until(PausedAt(0));
  page.Send("select fb1");
  CHECK_THAT(page.Text("\"id\":\"fb1\"").data, ContainsSubstring("\"fsm\":{\"mood\":\"calm\"}"));
  // At tick 3 all turn busy: the calm ones leave the population as the busy ones enter it.
  page.Send("run 3");
  const Message busy = page.Until([](const Message& m) {
    return !m.binary && m.data.find("\"type\":\"fsm\"") != std::string::npos && m.data.find("mood:busy") != std::string::npos;
  });
  CHECK_THAT(busy.data, ContainsSubstring("\"population\":{\"mood:busy\":3}"));
  // A reset starts them calm again.
  page.Until(PausedAt(3));
  page.Send("reset");
  const Message again = page.Until([](const Message& m) {
    return !m.binary && m.data.find("\"type\":\"fsm\"") != std::string::npos && m.data.find("mood:calm\":3") != std::string::npos;
  });
  CHECK_THAT(again.data, ContainsSubstring("\"population\":{\"mood:calm\":3}"));
}

// One HTTP request, the status and body of the answer.
std::pair<int, std::string> Get(std::uint16_t port, const std::string& target, http::verb verb = http::verb::get) {
  asio::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  Timeout(socket, 20);
  http::request<http::string_body> request(verb, target, 11);
  request.set(http::field::host, "127.0.0.1");
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  return {static_cast<int>(response.result_int()), response.body()};
}

TEST_CASE("the server serves its own files and nothing else", "[webview]") {
  webview::Server server({"127.0.0.1", 0, {{"/", "<html>the page</html>"}, {"/viewer.js", "// js"}}});
  CHECK(Get(server.Port(), "/") == std::pair<int, std::string>{200, "<html>the page</html>"});
  CHECK(Get(server.Port(), "/viewer.js?v=2").first == 200);
  for (const char* target : {"/../../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fetc%2fpasswd",
                             "//etc/passwd", "/viewer.js/../../etc/passwd", "/index.html%00", "/ws"})
    CHECK(Get(server.Port(), target).first == 404);
  CHECK(Get(server.Port(), "/", http::verb::post).first == 405);
  // Another web site open in the same browser may not open the stream.
  CHECK_THROWS(Client(server.Port(), "http://evil.example"));
  Client same_origin(server.Port(), "http://127.0.0.1:" + std::to_string(server.Port()));
}

TEST_CASE("a port in use is a clear error", "[webview]") {
  webview::Server first({"127.0.0.1", 0, {}});
  try {
    webview::Server second({"127.0.0.1", first.Port(), {}});
    FAIL("the second server started");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), ContainsSubstring("--serve 127.0.0.1:" + std::to_string(first.Port()) + ": cannot listen"));
    CHECK_THAT(e.what(), ContainsSubstring("another program listens there"));
  }
  CHECK_THROWS_WITH(webview::Server({"not-an-address", 0, {}}), ContainsSubstring("'not-an-address' is not an IP address"));
}

TEST_CASE("a client that reads nothing never holds the simulation thread", "[webview]") {
  webview::Server server({"127.0.0.1", 0, {}});
  // A client that connects and never reads: its socket buffers fill, and then it only gets
  // whatever is newest when it reads again.
  asio::io_context ioc;
  websocket::stream<tcp::socket> stalled(ioc);
  stalled.next_layer().connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), server.Port()));
  stalled.handshake("127.0.0.1", "/ws");
  auto looks = std::make_shared<webview::LookTable>();
  const std::uint32_t look = looks->Intern(std::string(2, '\0'));
  server.SetScene("{\"type\":\"scene\"}", looks);
  const auto start = std::chrono::steady_clock::now();
  for (int tick = 0; tick < 2000; ++tick) {
    auto s = std::make_shared<webview::Snapshot>();
    s->tick = tick;
    s->scene = 1;
    s->poses.resize(2000);
    for (std::size_t i = 0; i < s->poses.size(); ++i) s->poses[i] = webview::QuantizePose(i + tick, 0, 0, 0, 0, 0, 1, look);
    server.Publish(std::move(s));
    server.SendText("{\"type\":\"status\"}");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // 2000 ticks of 2000 entities (56 kB a frame, 112 MB if all were queued) in well under the
  // time it would take to send them.
  CHECK(seconds < 5.0);
  CHECK(server.FrameBytesSent() < 60'000'000);
}

}  // namespace
