#include "simulator/webview/viewer.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

#include "common/utility/csv.h"
#include "common/utility/errors.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"
#include "common/logging/log.h"
#include "simulator/webview/frames.h"
#include "simulator/webview/inspect.h"
#include "simulator/webview/recording.h"
#include "simulator/webview/web_server.h"

namespace swarmanoid::webview {
namespace {

using Clock = std::chrono::steady_clock;

std::string Number(double v) {
  char b[32];
  auto [end, ec] = std::to_chars(b, b + sizeof b, v);
  return std::string(b, end);
}

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool ParseDouble(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(out);
}

bool ParseCount(const std::string& text, std::uint64_t& out) {
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

std::string Message(const std::string& type, const std::string& text) {
  return "{\"type\":\"" + type + "\",\"text\":\"" + JsonEscape(text) + "\"}";
}

// Pacing and the figures of the status line.
struct Pace {
  double speed = 1.0;  // x real time, 0 = as fast as possible
  Clock::time_point next = Clock::now();
  Clock::time_point window_start = Clock::now();
  std::uint64_t window_ticks = 0;
  double rtf = 0, ticks_per_s = 0;
  void Ticked(double tick_s) {
    ++window_ticks;
    const auto now = Clock::now();
    const double wall = std::chrono::duration<double>(now - window_start).count();
    if (wall >= 1.0) {
      ticks_per_s = window_ticks / wall;
      rtf = ticks_per_s * tick_s;
      window_start = now;
      window_ticks = 0;
    }
    if (speed > 0) {
      next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tick_s / speed));
      if (next < now - std::chrono::milliseconds(500)) next = now;
    }
  }
  void Restart() {
    next = Clock::now();
    window_start = next;
    window_ticks = 0;
  }
};

}  // namespace

std::unique_ptr<sim::Simulation> ServeLive(Server& server, LiveOptions options) {
  std::unique_ptr<sim::Simulation> simulation = options.first ? std::move(options.first) : options.load(std::nullopt);
  std::uint64_t scene = 1;
  auto looks = std::make_shared<LookTable>();
  auto maker = std::make_unique<SnapshotMaker>(*simulation, *looks);
  RobotNotes notes;
  notes.Reset(*simulation);
  std::map<std::uint64_t, std::vector<std::string>> selected;  // per client: robot ids
  // The controllers' log lines, kept per robot for the inspector (and still printed).
  struct SinkGuard {
    bool on;
    ~SinkGuard() {
      if (on) Log::SetSink({});
    }
  } sink_guard{options.capture_logs};
  if (options.capture_logs)
    Log::SetSink([&notes](LogLevel, const std::string& line) {
      notes.Logged(Log::ThreadPrefix(), line);
      std::fprintf(stderr, "%s\n", line.c_str());
    });
  RecordingWriter* recorder = options.recorder;

  bool running = !options.start_paused;
  std::uint64_t run_left = 0;  // ticks left of "run N" (0: no limit)
  Pace pace;
  pace.speed = options.speed;
  std::string error;
  auto last_status = Clock::now() - std::chrono::seconds(1);
  bool dirty = true;  // the status and inspectors are due now

  // A page shows at most ~30 frames a second: a run going faster than that is sampled (at most
  // one snapshot per 1/30 s), unless it is recorded, which takes every tick.
  auto last_publish = Clock::now() - std::chrono::seconds(1);
  auto publish = [&] {
    last_publish = Clock::now();
    auto snapshot = maker->MakeShared(scene);
    if (recorder) recorder->Add(snapshot, looks);
    server.Publish(std::move(snapshot));
  };
  auto start_scene = [&] {
    server.SetScene(SceneJson(*simulation, "live", scene), looks);
    publish();
  };
  start_scene();

  std::size_t fsm_clients = 0;
  auto last_full_fsm = Clock::now();
  auto status = [&] {
    const auto& s = *simulation;
    const std::string j =
        "{\"type\":\"status\",\"tick\":" + std::to_string(s.Tick()) + ",\"time_s\":" + Number(s.Tick() * s.TickLength()) +
        ",\"robots\":" + std::to_string(s.GetSpace().Robots().size()) + ",\"running\":" + (running ? "true" : "false") +
        ",\"finished\":" + (s.IsFinished() ? "true" : "false") + ",\"speed\":" + Number(pace.speed) +
        ",\"real_time_factor\":" + Number(running ? pace.rtf : 0) + ",\"robot_steps_per_s\":" +
        Number(running ? pace.ticks_per_s * static_cast<double>(s.GetSpace().Robots().size()) : 0) +
        ",\"seed\":" + std::to_string(s.Seed()) + ",\"controller\":\"" + JsonEscape(server.ControllerName()) +
        "\",\"clients\":" + std::to_string(server.Clients()) + ",\"error\":\"" + JsonEscape(error) + "\"}";
    server.SendText(j);
    // The robots' FSM states (colours, the population plot): what changed, and everything when a
    // page joined and every 5 s.
    const std::size_t clients = server.Clients();
    const bool full = clients != fsm_clients || Clock::now() - last_full_fsm > std::chrono::seconds(5);
    if (full) last_full_fsm = Clock::now(), fsm_clients = clients;
    if (const std::string fsm = notes.FsmJson(s, full); !fsm.empty()) server.SendText(fsm);
    for (const auto& [client, ids] : selected)
      for (const auto& id : ids) server.SendText(InspectJson(s, notes, options.controller_params, id), client);
    last_status = Clock::now();
    dirty = false;
  };

  auto handle = [&](const ClientCommand& c) {
    const auto w = Words(c.text);
    if (w.empty()) return;
    const std::string& verb = w[0];
    // Anyone may inspect; steering is for the controlling page.
    if (verb == "select") {
      auto& ids = selected[c.client];
      ids.assign(w.begin() + 1, w.end());
      if (ids.size() > 16) ids.resize(16);
      dirty = true;
      return;
    }
    if (!c.controls)
      return server.SendText(Message("refused", "only the controlling page steers the run: " + server.ControllerName() +
                                                    " controls it"),
                             c.client);
    if (verb == "pause") running = false;
    else if (verb == "play") {
      running = true;
      run_left = 0;
      pace.Restart();
    } else if (verb == "step" || verb == "run") {
      std::uint64_t n = 1;
      if (verb == "run" && (w.size() != 2 || !ParseCount(w[1], n) || n == 0))
        return server.SendText(Message("refused", "run expects a number of ticks, e.g. run 100"), c.client);
      running = true;
      run_left = n;
      pace.Restart();
    } else if (verb == "speed") {
      double k;
      if (w.size() != 2 || !ParseDouble(w[1], k) || k < 0 || k > 1e6)
        return server.SendText(Message("refused", "speed expects a factor of real time (0 = as fast as possible)"),
                               c.client);
      pace.speed = k;
      pace.Restart();
    } else if (verb == "reset") {
      std::optional<std::uint64_t> seed;
      std::uint64_t n;
      if (w.size() == 2) {
        if (!ParseCount(w[1], n)) return server.SendText(Message("refused", "reset expects a seed, e.g. reset 7"), c.client);
        seed = n;
      } else {
        seed = simulation->Seed();
      }
      std::unique_ptr<sim::Simulation> next;
      try {
        next = options.load(seed);
      } catch (const std::exception& e) {
        return server.SendText(Message("error", std::string("reset failed: ") + e.what()), c.client);
      }
      if (recorder) {
        server.SendText(Message("log", "the recording ends at the reset: it holds the run before it"));
        recorder = nullptr;  // the caller finishes it
      }
      maker.reset();
      try {
        simulation->Finish(sim::RunEnd::kInterrupted);
      } catch (...) {
      }
      simulation = std::move(next);
      looks = std::make_shared<LookTable>();
      maker = std::make_unique<SnapshotMaker>(*simulation, *looks);
      notes.Reset(*simulation);
      ++scene;
      error.clear();
      running = false;
      start_scene();
    } else if (verb == "move") {
      double x, y, yaw = 0;
      if (w.size() < 4 || w.size() > 5 || !ParseDouble(w[2], x) || !ParseDouble(w[3], y) ||
          (w.size() == 5 && !ParseDouble(w[4], yaw)))
        return server.SendText(Message("refused", "move expects an id, x and y in m, and optionally yaw in rad"), c.client);
      if (running) return server.SendText(Message("refused", "pause the run before moving anything"), c.client);
      sim::Entity* e = simulation->GetSpace().Find(w[1]);
      if (!e) return server.SendText(Message("refused", "no entity '" + w[1] + "' in this run"), c.client);
      try {
        simulation->MoveEntity(*e, {x, y}, math::Radians(w.size() == 5 ? yaw : e->body.yaw.Value()));
      } catch (const InputError& err) {
        return server.SendText(Message("refused", std::string("move refused: ") + err.what()), c.client);
      }
      server.SendText(Message("moved", w[1]), c.client);
      publish();
    } else {
      return server.SendText(Message("refused", "unknown command '" + verb + "'"), c.client);
    }
    dirty = true;
  };

  while (!(options.stop && *options.stop)) {
    // Commands first; a paused run waits for them (briefly, so that a signal is seen).
    ClientCommand command;
    const bool ticking = running && !simulation->IsFinished();
    auto wait = std::chrono::milliseconds(ticking ? 0 : 100);
    if (ticking && pace.speed > 0) {
      const auto until = pace.next - Clock::now();
      if (until > Clock::duration::zero())
        wait = std::min(std::chrono::milliseconds(100), std::chrono::duration_cast<std::chrono::milliseconds>(until));
    }
    while (server.NextCommand(command, wait)) {
      handle(command);
      wait = std::chrono::milliseconds(0);
    }
    if (running && !simulation->IsFinished() && (pace.speed == 0 || Clock::now() >= pace.next)) {
      try {
        simulation->Step();
      } catch (const std::exception& e) {
        // The run pauses with the message instead of ending: the page shows it.
        error = CutQuotedValues(e.what());
        running = false;
        server.SendText(Message("error", error));
      }
      notes.Note(*simulation);
      pace.Ticked(simulation->TickLength());
      if (recorder || Clock::now() - last_publish >= std::chrono::milliseconds(33) || run_left == 1) publish();
      if (run_left > 0 && --run_left == 0) {
        running = false;
        dirty = true;
      }
      if (simulation->IsFinished()) {
        running = false;
        dirty = true;
      }
      if (!running) publish();
    }
    if (dirty || Clock::now() - last_status > std::chrono::milliseconds(200)) status();
  }
  return simulation;
}

void ServeReplay(Server& server, const std::string& path, const volatile std::sig_atomic_t* stop) {
  RecordingReader reader(path);
  auto looks = std::make_shared<LookTable>();
  std::string scene = reader.SceneJson();
  if (scene.empty() || scene[0] != '{') throw InputError(path + ": its scene is not a JSON object");
  scene = "{\"first_tick\":" + std::to_string(reader.FirstTick()) + ",\"last_tick\":" + std::to_string(reader.LastTick()) +
          "," + scene.substr(1);
  server.SetScene(scene, looks);
  std::uint64_t tick = reader.FirstTick();
  bool playing = true;
  Pace pace;
  std::string error;
  double tick_s = 0.1;
  if (auto at = scene.find("\"ticks_per_second\":"); at != std::string::npos) {
    const double tps = std::atof(scene.c_str() + at + 19);
    if (tps > 0) tick_s = 1.0 / tps;
  }
  auto show = [&] {
    try {
      auto snapshot = std::make_shared<Snapshot>(reader.At(tick, *looks));
      snapshot->scene = 1;
      tick = snapshot->tick;
      server.Publish(std::move(snapshot));
    } catch (const InputError& e) {
      error = e.what();
      playing = false;
      server.SendText(Message("error", error));
    }
  };
  auto last_status = Clock::now() - std::chrono::seconds(1);
  bool dirty = true;
  show();
  while (!(stop && *stop)) {
    ClientCommand c;
    auto wait = std::chrono::milliseconds(playing ? 0 : 100);
    if (playing && pace.speed > 0) {
      const auto until = pace.next - Clock::now();
      if (until > Clock::duration::zero())
        wait = std::min(std::chrono::milliseconds(100), std::chrono::duration_cast<std::chrono::milliseconds>(until));
    }
    while (server.NextCommand(c, wait)) {
      wait = std::chrono::milliseconds(0);
      const auto w = Words(c.text);
      if (w.empty() || w[0] == "select") continue;
      if (!c.controls) {
        server.SendText(Message("refused", "only the controlling page steers the replay: " + server.ControllerName() + " controls it"), c.client);
        continue;
      }
      std::uint64_t n;
      double k;
      if (w[0] == "pause") playing = false;
      else if (w[0] == "play") {
        playing = true;
        pace.Restart();
      } else if (w[0] == "step") {
        playing = false;
        if (tick < reader.LastTick()) ++tick;
        show();
      } else if (w[0] == "seek" && w.size() == 2 && ParseCount(w[1], n)) {
        tick = std::clamp(n, reader.FirstTick(), reader.LastTick());
        show();
      } else if (w[0] == "speed" && w.size() == 2 && ParseDouble(w[1], k) && k >= 0) {
        pace.speed = k;
        pace.Restart();
      } else {
        server.SendText(Message("refused", "a replay takes play, pause, step, seek TICK and speed K"), c.client);
      }
      dirty = true;
    }
    if (playing && (pace.speed == 0 || Clock::now() >= pace.next)) {
      if (tick >= reader.LastTick()) {
        playing = false;
      } else {
        ++tick;
        show();
        pace.Ticked(tick_s);
      }
      dirty = dirty || !playing;
    }
    if (dirty || Clock::now() - last_status > std::chrono::milliseconds(200)) {
      server.SendText("{\"type\":\"status\",\"mode\":\"replay\",\"tick\":" + std::to_string(tick) + ",\"time_s\":" +
                      Number(tick * tick_s) + ",\"robots\":" + std::to_string([&] {
                        std::size_t robots = 0;
                        for (std::size_t at = scene.find("\"robot\":true"); at != std::string::npos; at = scene.find("\"robot\":true", at + 1)) ++robots;
                        return robots;
                      }()) + ",\"running\":" + (playing ? "true" : "false") + ",\"speed\":" + Number(pace.speed) +
                      ",\"first_tick\":" + std::to_string(reader.FirstTick()) + ",\"last_tick\":" +
                      std::to_string(reader.LastTick()) + ",\"controller\":\"" + JsonEscape(server.ControllerName()) +
                      "\",\"clients\":" + std::to_string(server.Clients()) + ",\"error\":\"" + JsonEscape(error) + "\"}");
      last_status = Clock::now();
      dirty = false;
    }
  }
}

}  // namespace swarmanoid::webview
