#pragma once
// The browser viewer's two front ends: a live run steered from the page (`swarmanoid run
// --serve`), and the replay of a recording (`swarmanoid view FILE --serve`). Both stream
// through a Server (web_server.h); the commands a page sends are in docs/viewer.md.
#include <csignal>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace swarmanoid::sim {
class Simulation;
}

namespace swarmanoid::webview {

class Server;
class RecordingWriter;

struct LiveOptions {
  // The run, loaded (or null: `load` makes it).
  std::unique_ptr<sim::Simulation> first;
  // Builds the run (again, for a reset: with the seed the page asked for, if any).
  std::function<std::unique_ptr<sim::Simulation>(std::optional<std::uint64_t> seed)> load;
  // Records every tick of the first run (a reset ends the recording), or null.
  RecordingWriter* recorder = nullptr;
  bool start_paused = false;
  double speed = 1.0;  // x real time; 0 = as fast as possible
  // Each <controllers> entry's parameters, for the inspector (ControllerParams, inspect.h).
  std::map<std::string, std::string> controller_params;
  // Whether the controllers' log lines are kept for the inspector (the log's sink is replaced
  // meanwhile: the lines still go to stderr).
  bool capture_logs = false;
  // Set by a signal: the loop returns after the current tick.
  const volatile std::sig_atomic_t* stop = nullptr;
};

// Runs until `stop`: ticks while the controlling page says so (a run that reaches its end, or
// whose controller throws, pauses with the reason shown). Returns the last simulation, not
// finished (the caller settles its outputs).
std::unique_ptr<sim::Simulation> ServeLive(Server& server, LiveOptions options);

// Replays a recording until `stop` (InputError when it cannot be read).
void ServeReplay(Server& server, const std::string& path, const volatile std::sig_atomic_t* stop);

}  // namespace swarmanoid::webview
