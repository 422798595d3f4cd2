// The swarmanoid command: run an experiment, render one of its frames, list plugins.
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "common/logging/log.h"
#include "simulator/cli/batch.h"
#include "simulator/cli/new_controller.h"
#include "simulator/compat_xml.h"
#include "simulator/experiment_loader.h"
#include "simulator/memory_budget.h"
#include "simulator/simulation.h"
#ifdef SWARMANOID_WEBVIEW
#include "simulator/webview/frames.h"
#include "simulator/webview/inspect.h"
#include "simulator/webview/recording.h"
#include "simulator/webview/viewer.h"
#include "simulator/webview/web_server.h"
#endif

#ifndef SWARMANOID_VERSION
#define SWARMANOID_VERSION "0.0.0"
#endif

namespace {

using namespace swarmanoid;

constexpr const char* kHelpHead = R"(usage: swarmanoid COMMAND [options]   (swarmanoid COMMAND --help: that command alone)

commands:
)";

// One section per command: the whole help is their concatenation, `swarmanoid COMMAND --help`
// prints its own.
constexpr const char* kRunHelp = R"(  run FILE [options]     run an experiment file headless
      --seed N           override <experiment random_seed>
      --threads N        override <system threads> (results do not depend on it)
      --ticks N          run N ticks, overriding <experiment length>
      --set PATH=VALUE   set an attribute before loading, e.g.
                         --set arena/distribute/entity/@quantity=100
                         --set "controllers/*[@id='fdc']/params/@velocity=10" is not
                         supported; steps are element names, name[N] or name[@attr='v']
      --profile          print the time spent in each phase of the tick
      --hil ROBOT_ID@PORT  hardware-in-the-loop: leave that robot's controller out and serve
                         its sensors and actuators on 127.0.0.1:PORT (or HOST:PORT, or
                         unix:PATH), tick by tick, to a robot executable (real_robot/)
      --hil-timeout S    seconds to wait for a HIL robot to connect and to answer (30)
      --out DIR          the run's output folder (default output/NAME/ under the current
                         folder, NAME the experiment file's name without .xml): the outputs
                         the file names (<text file>, states_file, <osmesa directory>...)
                         go there; created when the run starts, listed in the summary
      --allow-output-anywhere   let the file's outputs leave the output folder (absolute
                         paths, ".."); without it they are an error
      --result FILE      write the run's outcome (status ok, failed or interrupted, ticks,
                         loop-function results) as JSON to FILE, atomically, in every case
      --serve [HOST:]PORT  watch and steer the run in a browser at http://127.0.0.1:PORT/
                         (docs/viewer.md): play, pause, step, run N ticks, reset, inspect and
                         move robots; the run goes on until Ctrl-C. HOST other than loopback
                         exposes it to the network (a warning says so). PORT 0: any free port.
                         The file may ask for it: <visualization><webview port="8080"/>
      --paused           with --serve: start paused
      --record FILE      record every tick for `swarmanoid view` (zstd, indexed; FILE
                         relative to the output folder, like the file's outputs)
      --quiet            print nothing but errors
      Outputs are written to temporary files and replace earlier ones when the run finishes;
      a run that fails or is interrupted (Ctrl-C, SIGTERM: it ends the tick and exits 130)
      leaves earlier outputs as they were and keeps its own as NAME.partial.
)";
constexpr const char* kRenderHelp = R"(  render FILE --out PNG [options]
                         render one frame of an experiment at a tick, headless (the
                         osmesa plugin: the file's first <osmesa> camera and overlays, or an
                         overview of the arena); the file's other outputs are left out
      --tick N           the tick to show (default 0; beyond the length is fine)
      --out PNG          the image to write (not the output folder: for render it is the image)
      --width N, --height N   image size in pixels (default: the <osmesa> element's, or 1280x720)
      --camera ID        the <camera> of that id (or camera0, camera1... by position)
      --overlays LIST    e.g. ids,trails=20,rays,rab,fsm (sets <overlays>)
      --seed N, --threads N, --set PATH=VALUE, --quiet   as for run
)";
// (the batch command's lines come from batch.cpp)
constexpr const char* kArgos3Help = R"(  argos3 -c FILE [options]
                         ARGoS3's command line: run an ARGoS3 experiment file (as run FILE;
                         -z and -n are accepted, -l/-e redirect output, -q NAME queries)
)";
constexpr const char* kViewHelp = R"(  view FILE [--serve [HOST:]PORT]
                         replay a recording (run --record) in the browser viewer, with a
                         timeline to seek (default 127.0.0.1:8080); until Ctrl-C
)";
constexpr const char* kQueryHelp = R"(  query [KIND|NAME] [--markdown]
                         list installed plugins (all, one kind, or one plugin in detail);
                         kinds: controller sensor actuator physics_engine entity medium
                                loop_functions visualization behavior utility
      --markdown         every plugin in detail as a Markdown reference (docs/reference.md)
)";
constexpr const char* kHelpTail = R"(  --help                 this text
  --version              the version

environment:
  SWARMANOID_PLUGIN_PATH  extra folders (colon-separated) searched for plugin libraries
  SWARMANOID_LUA_MEMORY_MB  what all Lua scripts together may allocate (default 1024)
  SWARMANOID_LUA_WATCHDOG_S  seconds a call into a Lua script may run before the run is
                         stopped (default 60; the instruction limit stops scripts long before)

exit status: 0 success, 1 bad input or a failed run, 2 bad command line, 3 internal error
)";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Printed after the error message: where a failed run's own outputs went.
std::string g_after_error;

// SIGINT, SIGTERM during the tick loop: the run ends after the current tick.
volatile std::sig_atomic_t g_stop_signal = 0;
void OnStopSignal(int signal) { g_stop_signal = signal; }

// Handlers for the tick loop only (while loading, a signal ends the process: nothing has been
// opened yet). A second signal ends the process at once.
void CatchStopSignals() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// "a.csv (12 KB)", "frames/ (301 files)": one output as the summary lists it.
std::string DescribeWritten(const std::string& path, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool dir = !path.empty() && path.back() == '/';
  const fs::path p = dir ? fs::path(path.substr(0, path.size() - 1)) : fs::path(path);
  std::string shown = p.string();
  const std::string prefix = folder + "/";
  if (shown.rfind(prefix, 0) == 0) shown = shown.substr(prefix.size());
  if (dir) {
    std::size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(p, ec))
      if (e.is_regular_file(ec)) ++files;
    return shown + "/ (" + std::to_string(files) + " files)";
  }
  const auto size = fs::is_regular_file(p, ec) ? fs::file_size(p, ec) : 0;
  return fs::is_regular_file(p, ec) ? shown + " (" + sim::FormatBytes(size) + ")" : shown;
}

// Where a failed run's outputs went, said after its error.
void NoteFailedOutputs(const sim::Simulation& simulation) {
  const auto written = simulation.Outputs().Written();
  if (written.empty()) return;
  g_after_error = "swarmanoid: the failed run's outputs so far (earlier ones are left as they were):";
  for (const auto& w : written) g_after_error += "\n  " + w;
}

// output/NAME/ under the current folder, NAME the file's name without its extension.
std::string DefaultOutputDir(const std::string& experiment) {
  return (std::filesystem::path("output") / std::filesystem::path(experiment).stem()).string();
}

template <typename T>
T ParseNumber(const std::string& flag, const std::string& text) {
  T value{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    throw UsageError(flag + " expects a non-negative integer, found '" + text + "'");
  return value;
}

long PeakRssKiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void PrintHelp(std::FILE* out) {
  std::fputs(kHelpHead, out);
  for (const char* section : {kRunHelp, kRenderHelp, cli::kBatchHelp, kArgos3Help, kViewHelp, kQueryHelp, cli::kNewHelp}) std::fputs(section, out);
  std::fputs(kHelpTail, out);
}

// --serve's and view's [HOST:]PORT: 127.0.0.1 unless a host is given.
std::pair<std::string, std::uint16_t> ParseServe(const std::string& spec) {
  const auto colon = spec.rfind(':');
  std::string host = colon == std::string::npos ? "127.0.0.1" : spec.substr(0, colon);
  const std::string port = colon == std::string::npos ? spec : spec.substr(colon + 1);
  if (host == "localhost") host = "127.0.0.1";
  unsigned value = 0;
  auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value > 65535)
    throw UsageError("--serve expects PORT or HOST:PORT (0 to 65535), found '" + spec + "'");
  return {host, static_cast<std::uint16_t>(value)};
}

// The file's request for the viewer: <webview port=...> (or ARGoS's <qt-opengl>), "" if none.
std::string ServeFromFile(const ConfigDocument& doc) {
  auto vis = doc.Root().Child("visualization");
  if (!vis) return "";
  if (auto w = vis->Child("webview")) return w->Has("port") ? w->GetText("port") : "8080";
  if (vis->Child("qt-opengl")) {
    std::fprintf(stderr, "swarmanoid: <qt-opengl> is served as the browser viewer on 127.0.0.1:8080 (docs/viewer.md)\n");
    return "8080";
  }
  return "";
}

// A file the command line names for the run to write (--record): relative to the output
// folder, and inside it unless outputs may go anywhere.
std::string ResolveCommandLineOutput(const std::string& option, const std::string& path, const std::string& out_dir,
                                     bool anywhere) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(out_dir).lexically_normal();
  const fs::path p = (fs::path(path).is_absolute() ? fs::path(path) : dir / path).lexically_normal();
  const auto [d, q] = std::mismatch(dir.begin(), dir.end(), p.begin(), p.end());
  if (!anywhere && d != dir.end())
    throw InputError(option + " " + path + ": it is outside the run's output folder " + dir.string() +
                     " (a relative path goes inside it; --allow-output-anywhere allows others)");
  if (p.filename().empty()) throw InputError(option + " " + path + ": it names a folder, not a file");
  return p.string();
}

#ifdef SWARMANOID_WEBVIEW
std::unique_ptr<webview::Server> StartServer(const std::string& spec, bool quiet) {
  const auto [host, port] = ParseServe(spec);
  webview::Server::Options o;
  o.host = host;
  o.port = port;
  o.files = webview::LoadPageFiles(webview::PageDir());
  auto server = std::make_unique<webview::Server>(std::move(o));
  if (host.rfind("127.", 0) != 0 && host != "::1")
    std::fprintf(stderr,
                 "swarmanoid: warning: the viewer listens on %s: anyone who can reach this machine there can watch "
                 "and steer the run\n",
                 host.c_str());
  // Always printed (tests and scripts read the port from it), even with --quiet.
  (void)quiet;
  std::printf("swarmanoid: viewer at http://%s:%u/ (Ctrl-C ends it)\n", host.c_str(), unsigned(server->Port()));
  std::fflush(stdout);
  return server;
}

int View(const std::vector<std::string>& args) {
  std::string file, serve = "8080";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--serve") {
      if (i + 1 >= args.size()) throw UsageError("--serve needs a value");
      serve = args[++i];
    } else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a + " (see swarmanoid --help)");
    else if (file.empty()) file = a;
    else throw UsageError("view takes one recording");
  }
  if (file.empty()) throw UsageError("view needs a recording (made by swarmanoid run --record FILE)");
  { webview::RecordingReader check(file); }  // a bad file is an error before anything listens
  auto server = StartServer(serve, false);
  CatchStopSignals();
  webview::ServeReplay(*server, file, &g_stop_signal);
  return 0;
}
#endif

// `swarmanoid COMMAND --help`: the command's own section, or nullptr for an unknown command.
const char* CommandHelp(const std::string& command) {
  if (command == "run") return kRunHelp;
  if (command == "render") return kRenderHelp;
  if (command == "batch") return cli::kBatchHelp;
  if (command == "query") return kQueryHelp;
  if (command == "view") return kViewHelp;
  if (command == "new") return cli::kNewHelp;
  return nullptr;
}

bool AsksForHelp(const std::vector<std::string>& args) {
  return std::any_of(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
}

int Run(const std::vector<std::string>& args) {
  std::string file;
  sim::RunOptions options;
  std::vector<std::string> overrides;
  bool quiet = false;
  std::string result_file;  // --result: the run's outcome as JSON, for batches
  std::string out_dir;      // --out
  std::string serve;        // --serve [HOST:]PORT
  std::string record;       // --record FILE
  bool paused = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--seed") options.seed = ParseNumber<std::uint64_t>(a, value());
    else if (a == "--threads") {
      options.threads = ParseNumber<unsigned>(a, value());
      if (*options.threads == 0 || *options.threads > 256) throw UsageError("--threads expects 1 to 256");
    } else if (a == "--ticks") options.ticks = ParseNumber<std::uint64_t>(a, value());
    else if (a == "--set") overrides.push_back(value());
    else if (a == "--profile") options.profile = true;
    else if (a == "--hil") {
      const std::string spec = value();
      const auto at = spec.find('@');
      if (at == std::string::npos || at == 0 || at + 1 == spec.size())
        throw UsageError("--hil expects ROBOT_ID@PORT (or ROBOT_ID@HOST:PORT, ROBOT_ID@unix:PATH), found '" + spec + "'");
      options.hil.emplace_back(spec.substr(0, at), spec.substr(at + 1));
    } else if (a == "--hil-timeout") {
      const std::string text = value();
      char* end = nullptr;
      const double seconds = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(seconds > 0) || seconds > 86400)
        throw UsageError("--hil-timeout expects seconds in (0, 86400], found '" + text + "'");
      options.hil_timeout_s = seconds;
    }
    else if (a == "--result") result_file = value();
    else if (a == "--out") out_dir = value();
    else if (a == "--allow-output-anywhere") options.output_anywhere = true;
    else if (a == "--quiet") quiet = true;
    else if (a == "--serve") serve = value();
    else if (a == "--record") record = value();
    else if (a == "--paused") paused = true;
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a + " (see swarmanoid --help)");
    else if (file.empty()) file = a;
    else throw UsageError("more than one experiment file given");
  }
  if (file.empty()) throw UsageError("run needs an experiment file");
  if (paused && serve.empty()) throw UsageError("--paused needs --serve");
  if (out_dir.empty()) out_dir = DefaultOutputDir(file);
  options.output_dir = out_dir;

  cli::RunResult result;
  result.seed = options.seed.value_or(0);
  // Whether a failed result may be written: not onto the experiment file, nor into a folder
  // that is not there (checked fully, against every input and output, once the file has loaded).
  bool result_writable = false;
  if (!result_file.empty()) {
    sim::OutputFolder probe;
    probe.Configure(out_dir, false);
    probe.CheckCommandLineOutput("--result", result_file);
    struct stat r {}, x {};
    if (::stat(result_file.c_str(), &r) == 0 && ::stat(file.c_str(), &x) == 0 && r.st_dev == x.st_dev && r.st_ino == x.st_ino)
      throw InputError("--result " + result_file + ": it is the experiment file " + file +
                       ": an output may not replace a file the run reads");
    result_writable = true;
  }
  try {
  ConfigDocument doc = ConfigDocument::LoadFile(file);
  for (const auto& o : overrides) doc.ApplyOverride(o);
  // Checked at load, before anything is opened: a result that could not be written must not
  // cost a whole run, and a run that cannot end must not start.
  if (!result_file.empty()) options.command_line_outputs.push_back({"--result", result_file});
  // An ARGoS3 file is translated first (notices on stderr); --set paths name its own elements.
  const sim::Argos3Translation argos3 = sim::TranslateArgos3AndNotify(doc, !quiet);
  // The browser viewer: --serve, or the file's <visualization><webview port=...> (and ARGoS's
  // <qt-opengl>, served the same way).
  if (serve.empty()) serve = ServeFromFile(doc);
  // --record: a path inside the output folder, checked like the file's outputs.
  std::string record_path;
  if (!record.empty()) {
    record_path = ResolveCommandLineOutput("--record", record, out_dir, options.output_anywhere);
  }
#ifndef SWARMANOID_WEBVIEW
  if (!serve.empty() || !record.empty())
    throw InputError("--serve and --record need the browser viewer, which this build lacks (it needs Boost's headers "
                     "and zstd: run scripts/setup, then rebuild)");
#else
  std::unique_ptr<webview::Server> server;
  if (!serve.empty()) server = StartServer(serve, quiet);
#endif
  // A served run goes on until Ctrl-C: it need not end by itself.
  // An ARGoS3 file of length 0 runs, as in ARGoS3, until its loop functions end it or until
  // it is interrupted; a swarmanoid file must say how it ends.
  options.require_end = serve.empty() && !argos3.translated;
  auto load = [&](std::optional<std::uint64_t> seed) {
    auto s = std::make_unique<sim::Simulation>();
    sim::RunOptions o = options;
    if (seed) o.seed = seed;
    s->Load(doc, o);
    return s;
  };
  std::unique_ptr<sim::Simulation> owned = load(std::nullopt);
  if (argos3.translated && owned->MaxTicks() == 0 && !quiet && serve.empty())
    LogInfo() << "ARGoS3: " << file << ": length 0: the run goes on until "
              << (owned->GetLoopFunctions() ? "the loop functions end it, " : "") << "--ticks N or Ctrl-C";
#ifdef SWARMANOID_WEBVIEW
  std::unique_ptr<webview::RecordingWriter> recorder;
  auto record_looks = std::make_shared<webview::LookTable>();
  std::unique_ptr<webview::SnapshotMaker> record_maker;
  if (!record_path.empty()) {
    // Checked like the file's outputs once the folder is there: not an input, not another output.
    // (The folder is there once the run starts, even when the file itself writes nothing.)
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(record_path).parent_path(), ec);
    owned->Outputs().CheckCommandLineOutput("--record", record_path);
    recorder = std::make_unique<webview::RecordingWriter>(record_path, webview::SceneJson(*owned, "replay", 1),
                                                          owned->GetSpace().Entities().size());
    if (!server) {
      record_maker = std::make_unique<webview::SnapshotMaker>(*owned, *record_looks);
      recorder->Add(record_maker->MakeShared(1), record_looks);
    }
  }
#endif

  const bool progress = !quiet && isatty(STDERR_FILENO) && serve.empty();
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  CatchStopSignals();
  try {
#ifdef SWARMANOID_WEBVIEW
    if (server) {
      webview::LiveOptions live;
      live.first = std::move(owned);
      live.load = load;
      live.recorder = recorder.get();
      live.start_paused = paused;
      live.controller_params = webview::ControllerParams(doc);
      live.capture_logs = true;
      live.stop = &g_stop_signal;
      owned = webview::ServeLive(*server, std::move(live));
    }
#endif
    sim::Simulation& simulation = *owned;
    while (serve.empty() && !simulation.IsFinished() && !g_stop_signal) {
      simulation.Step();
#ifdef SWARMANOID_WEBVIEW
      if (recorder) recorder->Add(record_maker->MakeShared(1), record_looks);
#endif
      if (progress) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last > std::chrono::seconds(1)) {
          last = now;
          if (simulation.MaxTicks() == 0)
            std::fprintf(stderr, "\r  tick %llu", static_cast<unsigned long long>(simulation.Tick()));
          else
            std::fprintf(stderr, "\r  tick %llu / %llu", static_cast<unsigned long long>(simulation.Tick()),
                         static_cast<unsigned long long>(simulation.MaxTicks()));
        }
      }
    }
  } catch (...) {
    // A failed run still ends cleanly: loop functions write their metrics and the outputs keep
    // what they had, as NAME.partial beside the earlier ones. The first failure is reported.
    if (progress) std::fprintf(stderr, "\r%40s\r", "");
#ifdef SWARMANOID_WEBVIEW
    if (recorder) {
      try {
        recorder->Finish(false);
      } catch (...) {
      }
    }
#endif
    if (owned) {
      try {
        owned->Finish(sim::RunEnd::kFailed);
      } catch (...) {
      }
      NoteFailedOutputs(*owned);
    }
    throw;
  }
  sim::Simulation& simulation = *owned;
  std::string recorded;
#ifdef SWARMANOID_WEBVIEW
  server.reset();
  if (recorder) recorded = recorder->Finish(!g_stop_signal || simulation.IsFinished());
#endif
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A served run that reached its end, ended with Ctrl-C, finished.
  const int stop_signal = serve.empty() || !simulation.IsFinished() ? static_cast<int>(g_stop_signal) : 0;
  if (progress) std::fprintf(stderr, "\r%40s\r", "");
  try {
    simulation.Finish(stop_signal ? sim::RunEnd::kInterrupted : sim::RunEnd::kFinished);
  } catch (...) {
    NoteFailedOutputs(simulation);  // the end failed (a full disk at the last flush)
    throw;
  }
  if (!result_file.empty()) {
    result.status = stop_signal ? "interrupted" : "ok";
    result.seed = simulation.Seed();
    result.ticks = simulation.Tick();
    result.robots = simulation.GetSpace().Robots().size();
    result.wall_s = wall;
    if (stop_signal) result.error = std::string("interrupted by ") + (stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
    if (auto* lf = simulation.GetLoopFunctions()) {
      result.finished_by_loop_functions = lf->IsExperimentFinished();
      result.metrics = lf->Results();
    }
    cli::WriteRunResult(result_file, result);
  }
  if (stop_signal) {
    std::string message = std::string("swarmanoid: interrupted by ") + (stop_signal == SIGINT ? "SIGINT" : "SIGTERM") +
                          " after tick " + std::to_string(simulation.Tick()) +
                          (simulation.MaxTicks() ? " of " + std::to_string(simulation.MaxTicks()) : std::string()) +
                          "; earlier outputs are left as they were";
    auto written = simulation.Outputs().Written();
    if (!recorded.empty()) written.push_back(recorded + " (the recording)");
    if (!written.empty()) message += "; this run's, in whole lines up to that tick:";
    for (const auto& w : written) message += "\n  " + w;
    if (!result_file.empty()) message += "\n  result (status interrupted): " + result_file;
    std::fprintf(stderr, "%s\n", message.c_str());
    return 130;
  }

  if (!quiet) {
    const std::size_t robots = simulation.GetSpace().Robots().size();
    const double steps = static_cast<double>(robots) * static_cast<double>(simulation.Tick());
    std::printf("swarmanoid: %s\n", file.c_str());
    std::printf("  robots          %zu (%zu entities)\n", robots, simulation.GetSpace().Entities().size());
    std::printf("  ticks           %llu (%.1f s simulated)\n",
                static_cast<unsigned long long>(simulation.Tick()),
                static_cast<double>(simulation.Tick()) * simulation.TickLength());
    std::printf("  threads         %u\n", simulation.Threads());
    std::printf("  set-up time     %.3f s\n", simulation.SetupSeconds());
    std::printf("  wall time       %.3f s\n", wall);
    std::printf("  robot-steps/s   %.0f\n", wall > 0 ? steps / wall : 0.0);
    std::printf("  peak memory     %.1f MB\n", static_cast<double>(PeakRssKiB()) / 1024.0);
    bool any = false;
    for (const auto& v : simulation.Visualizations()) {
      const std::string d = v->Describe();
      if (d.empty()) continue;
      std::printf("  output          %s\n", d.c_str());
      any = true;
    }
    const auto written = simulation.Outputs().Written();
    if (!written.empty()) std::printf("  output folder   %s\n", simulation.Outputs().Dir().c_str());
    for (const auto& w : written) std::printf("  wrote           %s\n", DescribeWritten(w, simulation.Outputs().Dir()).c_str());
    if (!result_file.empty()) std::printf("  wrote           %s (the result)\n", result_file.c_str());
    if (!recorded.empty()) std::printf("  wrote           %s (the recording)\n", DescribeWritten(recorded, simulation.Outputs().Dir()).c_str());
    if (!any && written.empty()) std::printf("  output          none (add a <visualization> to write one)\n");
    // The loop functions' results: what --result and a batch's summary.csv record.
    if (auto* lf = simulation.GetLoopFunctions()) {
      const auto results = lf->Results();
      if (!results.empty()) std::printf("  results         (loop functions)\n");
      for (const auto& [name, value] : results) {
        char number[32];
        const auto end = std::to_chars(number, number + sizeof number, value).ptr;  // shortest form
        std::printf("    %-22s %.*s\n", name.c_str(), static_cast<int>(end - number), number);
      }
    }
    if (options.profile) {
      const auto& p = simulation.Profile();
      const double total = p.loop_functions + p.sense + p.control + p.physics + p.update + p.visualization;
      auto row = [&](const char* name, double s) {
        std::printf("    %-15s %9.3f s  %5.1f %%\n", name, s, total > 0 ? 100.0 * s / total : 0.0);
      };
      std::printf("  profile (time per phase over the run)\n");
      row("loop functions", p.loop_functions);
      row("sense", p.sense);
      row("control + act", p.control);
      row("physics", p.physics);
      row("update", p.update);
      row("visualization", p.visualization);
    }
  }
  return 0;
  } catch (const sim::CommandLineOutputError&) {
    throw;  // the result's own path is what is wrong: nothing is written there
  } catch (const std::exception& e) {
    // A failed run still leaves its result file, so that a batch marks it and goes on.
    if (!result_file.empty() && result_writable) {
      result.status = "failed";
      result.error = CutQuotedValues(e.what());
      try {
        cli::WriteRunResult(result_file, result);
      } catch (const std::exception&) {
      }
    }
    throw;
  }
}

// --- render ---------------------------------------------------------------------------------
// One frame of an experiment at a tick, for figures: the osmesa visualization is asked for that
// frame alone (Visualization::RequestFrame), configured by the file's first <osmesa> element
// (its cameras, style and overlays) or by its defaults; the file's other outputs are left out.

// Why `path` cannot be written, or "" when it can.
std::string WhyNotWritable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) return "it is a folder";
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) return "the folder " + parent.string() + " does not exist";
  if (fs::exists(p, ec) ? access(path.c_str(), W_OK) != 0 : access(parent.c_str(), W_OK) != 0)
    return std::strerror(errno);
  return "";
}

// Checks the command line's --camera and --overlays against the document (read only), so that
// a mistake is a usage error before anything is loaded, and fills them into `frame`.
void CheckRenderRequest(const ConfigDocument& doc, const std::string& camera, const std::string& overlays,
                        sim::FrameRequest& frame) {
  std::optional<ConfigNode> osmesa;
  if (auto vis = doc.Root().Child("visualization")) osmesa = vis->Child("osmesa");
  if (!camera.empty()) {
    std::vector<std::string> names;
    if (osmesa) {
      const auto cameras = osmesa->Children("camera");
      for (std::size_t i = 0; i < cameras.size(); ++i)
        names.push_back(cameras[i].Has("id") ? cameras[i].GetText("id") : "camera" + std::to_string(i));
    }
    if (std::find(names.begin(), names.end(), camera) == names.end()) {
      std::string known;
      for (const auto& n : names) known += " " + n;
      throw UsageError("--camera " + camera + ": the experiment's <osmesa> has no such camera" +
                       (known.empty() ? std::string(" (it has none)") : "; it has:" + known));
    }
    frame.camera = camera;
  }
  // name or name=value items, as <overlays> takes them.
  std::stringstream items(overlays);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq);
    if (name == "trails") {
      if (eq == std::string::npos) throw UsageError("--overlays: trails needs a length, e.g. trails=20");
      ParseNumber<unsigned>("--overlays trails", item.substr(eq + 1));
      frame.overlays.emplace_back(name, item.substr(eq + 1));
    } else if (name == "ids" || name == "rays" || name == "rab" || name == "fsm") {
      frame.overlays.emplace_back(name, eq == std::string::npos ? "true" : item.substr(eq + 1));
    } else {
      throw UsageError("--overlays: unknown overlay '" + name + "' (known: ids, trails=N, rays, rab, fsm)");
    }
  }
}

int Render(const std::vector<std::string>& args) {
  std::string file;
  sim::FrameRequest request;
  std::string camera, overlays;
  sim::RunOptions options;
  std::vector<std::string> overrides;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--tick") request.tick = ParseNumber<std::uint64_t>(a, value());
    else if (a == "--out") request.file = value();
    else if (a == "--width" || a == "--height") {
      const unsigned v = ParseNumber<unsigned>(a, value());
      if (v < 16 || v > 8192) throw UsageError(a + " expects 16 to 8192 pixels");
      (a == "--width" ? request.width_px : request.height_px) = v;
    } else if (a == "--camera") camera = value();
    else if (a == "--overlays") overlays = value();
    else if (a == "--seed") options.seed = ParseNumber<std::uint64_t>(a, value());
    else if (a == "--threads") {
      options.threads = ParseNumber<unsigned>(a, value());
      if (*options.threads == 0 || *options.threads > 256) throw UsageError("--threads expects 1 to 256");
    } else if (a == "--set") overrides.push_back(value());
    else if (a == "--quiet") quiet = true;
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a + " (see swarmanoid --help)");
    else if (file.empty()) file = a;
    else throw UsageError("more than one experiment file given");
  }
  if (file.empty()) throw UsageError("render needs an experiment file");
  if (request.file.empty()) throw UsageError("render needs --out FILE.png");
  if (const std::string why = WhyNotWritable(request.file); !why.empty())
    throw InputError("cannot write --out " + request.file + ": " + why);
  // The image is the command line's (the snapshot writes it where it is); whatever else the file
  // writes (its loop functions' files) goes to a scratch folder, removed at the end.
  request.file = std::filesystem::absolute(request.file).lexically_normal().string();
  options.command_line_outputs.push_back({"--out", request.file, true});
  std::string scratch = (std::filesystem::temp_directory_path() / "swarmanoid_render_XXXXXX").string();
  if (!mkdtemp(scratch.data())) throw InputError(std::string("render: cannot make a scratch folder: ") + std::strerror(errno));
  struct RemoveScratch {
    std::string path;
    ~RemoveScratch() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } remove_scratch{scratch};
  options.output_dir = scratch;

  // The plugin is optional (built only where OSMesa is): say so plainly rather than as an
  // unknown element of the file.
  {
    sim::Simulation probe;
    probe.Loader().LoadCorePlugins();
    if (!probe.Registry().Find("visualization", "osmesa"))
      throw InputError("render needs the osmesa visualization plugin, which is not installed (it is built when "
                       "Mesa's OSMesa and libpng are present: run scripts/setup, then rebuild)");
  }

  ConfigDocument doc = ConfigDocument::LoadFile(file);
  for (const auto& o : overrides) doc.ApplyOverride(o);
  sim::TranslateArgos3AndNotify(doc, !quiet);
  CheckRenderRequest(doc, camera, overlays, request);
  options.frame = request;
  // Run exactly to the tick asked for, whatever the experiment's length (0 ticks: the frame is
  // drawn at load).
  if (request.tick > 0) options.ticks = request.tick;
  sim::Simulation simulation;
  simulation.Load(doc, options);
  if (request.tick > 0)
    while (!simulation.IsFinished()) simulation.Step();
  simulation.Finish();
  if (!quiet)
    std::printf("swarmanoid: tick %llu of %s rendered to %s\n", static_cast<unsigned long long>(simulation.Tick()),
                file.c_str(), request.file.c_str());
  return 0;
}

// --- argos3 ---------------------------------------------------------------------------------
// ARGoS3's command line, for scripts that call `argos3 -c FILE`: the experiment runs as with
// `swarmanoid run FILE` (headless); swarmanoid's run options may follow.
int Query(const std::vector<std::string>& args);

int Argos3(const std::vector<std::string>& args) {
  std::vector<std::string> run;
  std::string file;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "-c" || a == "--config-file") {
      if (!file.empty()) throw UsageError("more than one experiment file given");
      file = value();
    } else if (a == "-z" || a == "--no-visualization" || a == "-n" || a == "--no-color") {
      // Headless and uncoloured already.
    } else if (a == "-l" || a == "--log-file" || a == "-e" || a == "--logerr-file") {
      const std::string path = value();
      std::FILE* stream = (a == "-l" || a == "--log-file") ? stdout : stderr;
      if (!std::freopen(path.c_str(), "w", stream)) throw InputError("cannot write " + a + " " + path + ": " + std::strerror(errno));
    } else if (a == "-q" || a == "--query") {
      const std::string what = value();
      return Query(what == "all" ? std::vector<std::string>{} : std::vector<std::string>{what});
    } else if (a == "-h" || a == "--help") {
      std::printf("usage: argos3 -c FILE [-z] [-n] [-l LOG] [-e LOGERR] [swarmanoid run options]\n"
                  "       argos3 -q all|NAME\n"
                  "Runs an ARGoS3 experiment file headless with swarmanoid (as swarmanoid run FILE).\n");
      return 0;
    } else if (a == "-v" || a == "--version") {
      std::printf("argos3 (swarmanoid %s, ARGoS3 compatibility)\n", SWARMANOID_VERSION);
      return 0;
    } else {
      run.push_back(a);
    }
  }
  if (file.empty()) throw UsageError("argos3 needs -c FILE (the experiment file)");
  run.insert(run.begin(), file);
  return Run(run);
}

void PrintEntry(const PluginInfo& info, bool detail, const std::vector<std::string>& carriers) {
  const std::string name = info.robot_state.empty() ? info.name : info.name + " (" + info.robot_state + ")";
  std::printf("  %-40s %s\n", name.c_str(), info.short_description.c_str());
  if (!detail) return;
  std::printf("      kind: %s\n      library: %s\n", info.kind.c_str(), info.library.c_str());
  if (!info.author.empty()) std::printf("      author: %s\n", info.author.c_str());
  if (!carriers.empty()) {
    std::printf("      robots:");
    for (const auto& r : carriers) std::printf(" %s", r.c_str());
    std::printf("\n");
  }
  if (!info.robot_state.empty()) std::printf("      robot state: %s\n", info.robot_state.c_str());
  if (!info.long_description.empty()) std::printf("      %s\n", info.long_description.c_str());
  if (!info.parameters.empty()) {
    std::printf("      parameters:\n");
    for (const auto& p : info.parameters)
      std::printf("        %-22s %-8s default %-8s %-6s %s\n", p.name.c_str(), p.type.c_str(),
                  p.default_value.empty() ? "(required)" : p.default_value.c_str(), p.unit.c_str(),
                  p.doc.c_str());
  }
  if (info.open_parameters)
    std::printf(info.kind == "behavior" ? "      (also takes the attributes its script reads)\n"
                                        : "      (also takes the parameters of its behaviors)\n");
}

// A table cell: no '|' or line break may end it early.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

// `query --markdown`: the core plugins (what every experiment can use without library=), in
// detail, as docs/reference.md. Only the build's and the install's plugin folders are read
// (not SWARMANOID_PLUGIN_PATH), so that the page depends on the source alone.
int QueryMarkdown() {
  ::unsetenv("SWARMANOID_PLUGIN_PATH");
  sim::Simulation simulation;
  simulation.Loader().LoadCorePlugins();
  const auto all = simulation.Registry().All();
  std::printf("# Reference\n\n"
              "Every plugin that an experiment can use without `library=`: the XML element, what it\n"
              "does, and every parameter it takes (type, default, unit). Generated from the plugin\n"
              "registry by `swarmanoid query --markdown` (`scripts/update_reference` rewrites this page;\n"
              "a test fails when it is out of date). `swarmanoid query NAME` prints one entry. The\n"
              "controllers and loop functions of `user/` are loaded by `library=` and are not listed.\n");
  const std::pair<const char*, const char*> kinds[] = {
      {"entity", "Entities"},           {"sensor", "Sensors"},
      {"actuator", "Actuators"},        {"physics_engine", "Physics engines"},
      {"medium", "Media"},              {"visualization", "Visualizations"},
      {"controller", "Controllers"},    {"loop_functions", "Loop functions"},
      {"behavior", "Behaviors"},        {"utility", "Utilities"}};
  for (const auto& [kind, title] : kinds) {
    std::vector<const PluginRegistry::Entry*> entries;
    for (const auto* e : all)
      if (e->info.kind == kind) entries.push_back(e);
    if (entries.empty()) continue;
    std::sort(entries.begin(), entries.end(), [](const auto* a, const auto* b) {
      return std::tie(a->info.name, a->info.robot_state) < std::tie(b->info.name, b->info.robot_state);
    });
    std::printf("\n## %s\n", title);
    for (const auto* e : entries) {
      const PluginInfo& info = e->info;
      std::printf("\n### `%s`", info.name.c_str());
      if (!info.robot_state.empty()) std::printf(" (%s)", info.robot_state.c_str());
      std::printf("\n\n%s\n", info.short_description.c_str());
      if (!info.long_description.empty()) std::printf("\n%s\n", info.long_description.c_str());
      if (!info.robots.empty()) {
        std::printf("\nRobots:");
        for (const auto& r : info.robots) std::printf(" `%s`", r.c_str());
        std::printf("\n");
      }
      if (!info.parameters.empty()) {
        std::printf("\n| parameter | type | default | unit | what |\n|---|---|---|---|---|\n");
        for (const auto& p : info.parameters) {
          std::string default_value = "(required)";
          if (!p.default_value.empty()) default_value = std::string(1, '`').append(Cell(p.default_value)).append(1, '`');
          std::printf("| `%s` | %s | %s | %s | %s |\n", Cell(p.name).c_str(), Cell(p.type).c_str(),
                      default_value.c_str(), Cell(p.unit).c_str(), Cell(p.doc).c_str());
        }
      }
      if (info.open_parameters)
        std::printf(info.kind == "behavior" ? "\nAlso takes the attributes its script reads.\n"
                                            : "\nAlso takes the parameters of its behaviors.\n");
    }
  }
  return 0;
}

int Query(const std::vector<std::string>& args) {
  if (std::find(args.begin(), args.end(), "--markdown") != args.end()) {
    if (args.size() > 1) throw UsageError("query --markdown takes no other argument");
    return QueryMarkdown();
  }
  for (const auto& a : args)
    if (!a.empty() && a[0] == '-') throw UsageError("query: unknown option " + a + " (see swarmanoid query --help)");
  if (args.size() > 1) throw UsageError("query takes at most one argument");
  sim::Simulation simulation;
  simulation.Loader().LoadCorePlugins();
  // User controller libraries live in the plugin folders too: list them as well.
  for (const auto& dir : simulation.Loader().SearchDirs("")) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.path().extension() != ".so") continue;
      try {
        simulation.Loader().Load(entry.path().string(), "");
      } catch (const std::exception& e) {
        LogWarning() << e.what();
      }
    }
  }
  const std::string filter = args.empty() ? "" : args[0];
  const auto all = simulation.Registry().All();
  // A robot's name (or its name without the dash) lists its entity type and every
  // device it carries.
  std::string robot = filter;
  for (const auto* e : all) {
    std::string undashed = e->info.name;
    undashed.erase(std::remove(undashed.begin(), undashed.end(), '-'), undashed.end());
    if (e->info.kind == "entity" && undashed == filter) robot = e->info.name;
  }
  const char* kinds[] = {"controller", "sensor",         "actuator",      "physics_engine", "entity",
                         "medium",     "loop_functions", "visualization", "behavior",       "utility"};
  bool is_kind = filter.empty();
  for (const char* k : kinds)
    if (filter == k) is_kind = true;
  int shown = 0;
  for (const char* kind : kinds) {
    if (is_kind && !filter.empty() && filter != kind) continue;
    bool header = false;
    for (const auto* e : all) {
      if (e->info.kind != kind) continue;
      const bool device = e->info.kind == "sensor" || e->info.kind == "actuator";
      const auto carriers = device ? simulation.Registry().Carriers(e->info) : e->info.robots;
      const bool match = is_kind || e->info.name == filter || e->info.name.rfind(filter + ":", 0) == 0 ||
                         e->info.name == robot ||
                         std::find(carriers.begin(), carriers.end(), robot) != carriers.end();
      if (!match) continue;
      if (!header) std::printf("%s:\n", kind);
      header = true;
      PrintEntry(e->info, !is_kind || !filter.empty(), carriers);
      ++shown;
    }
  }
  if (shown == 0) {
    std::vector<std::string> names;
    for (const auto* e : all) {
      names.push_back(e->info.name);
      names.push_back(e->info.name.substr(0, e->info.name.find(':')));
    }
    std::string message = "no plugin or kind named '" + filter + "'";
    const std::string near = NearestName(filter, names);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    throw InputError(message);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  // A closed pipe on stdout or stderr (| head) is an error on write, not a signal that kills a
  // run half-way; a file grown past ulimit -f is a write error (EFBIG) that names the file.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    if (args.empty()) {
      PrintHelp(stderr);
      return 2;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "--help" || command == "-h" || (command == "help" && rest.empty())) {
      PrintHelp(stdout);
      return 0;
    }
    // swarmanoid run --help, swarmanoid help run: one command's options.
    if (const char* help = CommandHelp(command == "help" ? rest[0] : command);
        help && (command == "help" || AsksForHelp(rest))) {
      // The section's first line is "  COMMAND ARGS     what it does": usage, then the rest.
      std::string text(help + 2);
      const auto gap = text.find("   ");
      const auto eol = text.find('\n');
      if (gap != std::string::npos && gap < eol) {
        const auto what = text.find_first_not_of(' ', gap);
        text = text.substr(0, gap) + "\n                         " + text.substr(what);
      }
      std::printf("usage: swarmanoid %s", text.c_str());
      std::printf("\nexit status: 0 success, 1 bad input or a failed run, 2 bad command line, 3 internal error\n");
      return 0;
    }
    if (command == "help") throw UsageError("help: unknown command '" + rest[0] + "' (see swarmanoid --help)");
    if (command == "--version") {
      std::printf("swarmanoid %s (plugin ABI %d)\n", SWARMANOID_VERSION, swarmanoid::kPluginAbiVersion);
      return 0;
    }
    if (command == "run") return Run(rest);
    if (command == "batch") return cli::Batch(rest);
    if (command == "query") return Query(rest);
    if (command == "render") return Render(rest);
    if (command == "new") return cli::NewCommand(rest, stdout);
    if (command == "argos3") return Argos3(rest);
#ifdef SWARMANOID_WEBVIEW
    if (command == "view") return View(rest);
#else
    if (command == "view") throw InputError("view needs the browser viewer, which this build lacks (run scripts/setup, then rebuild)");
#endif
    throw UsageError("unknown command '" + command + "' (see swarmanoid --help)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "swarmanoid: %s\n", e.what());
    return 2;
  } catch (const swarmanoid::cli::NewUsageError& e) {
    std::fprintf(stderr, "swarmanoid: %s\n", e.what());
    return 2;
  } catch (const swarmanoid::LogicError& e) {
    std::fprintf(stderr, "swarmanoid: internal error (please report it): %s\n",
                 swarmanoid::CutQuotedValues(e.what()).c_str());
    return 3;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "swarmanoid: error: out of memory (std::bad_alloc)\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmanoid: error: %s\n", swarmanoid::CutQuotedValues(e.what()).c_str());
    if (!g_after_error.empty()) std::fprintf(stderr, "%s\n", g_after_error.c_str());
    return 1;
  }
}
