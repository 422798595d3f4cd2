// The swarmanoid command: run an experiment, render one of its frames, list plugins.
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "common/logging/log.h"
#include "simulator/cli/batch.h"
#include "simulator/compat_xml.h"
#include "simulator/experiment_loader.h"
#include "simulator/simulation.h"

#ifndef SWARMANOID_VERSION
#define SWARMANOID_VERSION "0.0.0"
#endif

namespace {

using namespace swarmanoid;

constexpr const char* kHelp = R"(usage: swarmanoid COMMAND [options]

commands:
  run FILE [options]     run an experiment file headless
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
      --result FILE      write the run's outcome (status, ticks, loop-function results) as
                         JSON to FILE, atomically, also when the run fails
      --quiet            print nothing but errors
  render FILE --out PNG [options]
                         render one frame of an experiment at a tick, headless (the
                         osmesa plugin: the file's first <osmesa> camera and overlays, or an
                         overview of the arena); the file's other outputs are left out
      --tick N           the tick to show (default 0; beyond the length is fine)
      --out PNG          the image to write
      --width N, --height N   image size in pixels (default: the <osmesa> element's, or 1280x720)
      --camera ID        the <camera> of that id (or camera0, camera1... by position)
      --overlays LIST    e.g. ids,trails=20,rays,rab,fsm (sets <overlays>)
      --seed N, --threads N, --set PATH=VALUE, --quiet   as for run
)";
// (the batch command's lines come from batch.cpp, between the two halves)
constexpr const char* kHelpTail = R"(  argos3 -c FILE [options]
                         ARGoS3's command line: run an ARGoS3 experiment file (as run FILE;
                         -z and -n are accepted, -l/-e redirect output, -q NAME queries)
  query [KIND|NAME]      list installed plugins (all, one kind, or one plugin in detail);
                         kinds: controller sensor actuator physics_engine entity
                                loop_functions visualization
  --help                 this text
  --version              the version

environment:
  SWARMANOID_PLUGIN_PATH  extra folders (colon-separated) searched for plugin libraries

exit status: 0 success, 1 bad input or a failed run, 2 bad command line, 3 internal error
)";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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
  std::fputs(kHelp, out);
  std::fputs(cli::kBatchHelp, out);
  std::fputs(kHelpTail, out);
}

int Run(const std::vector<std::string>& args) {
  std::string file;
  sim::RunOptions options;
  std::vector<std::string> overrides;
  bool quiet = false;
  std::string result_file;  // --result: the run's outcome as JSON, for batches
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
    else if (a == "--quiet") quiet = true;
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a + " (see swarmanoid --help)");
    else if (file.empty()) file = a;
    else throw UsageError("more than one experiment file given");
  }
  if (file.empty()) throw UsageError("run needs an experiment file");

  cli::RunResult result;
  result.seed = options.seed.value_or(0);
  try {
  ConfigDocument doc = ConfigDocument::LoadFile(file);
  for (const auto& o : overrides) doc.ApplyOverride(o);
  // An ARGoS3 file is translated first (notices on stderr); --set paths name its own elements.
  const sim::Argos3Translation argos3 = sim::TranslateArgos3AndNotify(doc, !quiet);
  sim::Simulation simulation;
  simulation.Load(doc, options);
  if (simulation.MaxTicks() == 0) {
    if (argos3.translated) {
      // As in ARGoS3: length 0 runs until the loop functions say so, or until interrupted.
      if (!quiet)
        LogInfo() << "ARGoS3: " << file << ": length 0: the run goes on until "
                  << (simulation.GetLoopFunctions() ? "the loop functions end it, " : "") << "--ticks N or Ctrl-C";
    } else if (!simulation.GetLoopFunctions()) {
      throw InputError(file + ": the experiment has length 0 and no loop functions to stop it; set "
                       "<experiment length> or pass --ticks");
    }
  }

  const bool progress = !quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  try {
    while (!simulation.IsFinished()) {
      simulation.Step();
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
    // A failed run still ends cleanly: outputs keep what they had and loop functions write
    // their metrics. The first failure is the one reported.
    if (progress) std::fprintf(stderr, "\r%40s\r", "");
    try {
      simulation.Finish();
    } catch (...) {
    }
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  simulation.Finish();
  if (progress && wall > 1.0) std::fprintf(stderr, "\r%40s\r", "");
  if (!result_file.empty()) {
    result.status = "ok";
    result.seed = simulation.Seed();
    result.ticks = simulation.Tick();
    result.robots = simulation.GetSpace().Robots().size();
    result.wall_s = wall;
    if (auto* lf = simulation.GetLoopFunctions()) {
      result.finished_by_loop_functions = lf->IsExperimentFinished();
      result.metrics = lf->Results();
    }
    cli::WriteRunResult(result_file, result);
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
    if (!any) std::printf("  output          none (add a <visualization> to write one)\n");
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
  } catch (const std::exception& e) {
    // A failed run still leaves its result file, so that a batch marks it and goes on.
    if (!result_file.empty()) {
      result.status = "failed";
      result.error = e.what();
      try {
        cli::WriteRunResult(result_file, result);
      } catch (const std::exception&) {
      }
    }
    throw;
  }
}

// --- render ---------------------------------------------------------------------------------
// One frame of an experiment at a tick, for figures: the document is edited before loading so
// that its <visualization> holds only one <osmesa> element (the file's first, with its cameras
// and overlays, or a new one with the overview camera), told to draw nothing but a snapshot.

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

struct RenderRequest {
  std::string out;
  std::uint64_t tick = 0;
  unsigned width = 0, height = 0;  // 0: the element's own (or 1280x720 for a new one)
  std::string camera;              // "" = the first
  std::string overlays;            // "ids,trails=20"
};

void PrepareRenderDocument(ConfigDocument& doc, const RenderRequest& request) {
  using tinyxml2::XMLElement;
  // The document owns its elements; ConfigNode hands out const views, and this is the one
  // place that edits a loaded document.
  auto* root = const_cast<XMLElement*>(doc.Root().Element());
  XMLElement* vis = root->FirstChildElement("visualization");
  if (!vis) vis = root->InsertNewChildElement("visualization");
  XMLElement* osmesa = nullptr;
  std::vector<XMLElement*> others;
  for (XMLElement* c = vis->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!osmesa && std::strcmp(c->Name(), "osmesa") == 0) osmesa = c;
    else others.push_back(c);
  }
  for (XMLElement* c : others) vis->DeleteChild(c);
  const bool existing = osmesa != nullptr;
  if (!osmesa) osmesa = vis->InsertNewChildElement("osmesa");
  osmesa->SetAttribute("period", 0);
  osmesa->DeleteAttribute("video");
  osmesa->SetAttribute("snapshot", request.out.c_str());
  osmesa->SetAttribute("snapshot_tick", static_cast<std::uint64_t>(request.tick));
  if (request.width || !existing) osmesa->SetAttribute("width", request.width ? request.width : 1280u);
  if (request.height || !existing) osmesa->SetAttribute("height", request.height ? request.height : 720u);

  // --camera: keep that camera only (the snapshot uses the first).
  if (!request.camera.empty()) {
    std::vector<XMLElement*> cameras;
    for (XMLElement* c = osmesa->FirstChildElement("camera"); c; c = c->NextSiblingElement("camera"))
      cameras.push_back(c);
    XMLElement* chosen = nullptr;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const char* id = cameras[i]->Attribute("id");
      const std::string name = id ? id : "camera" + std::to_string(i);
      names.push_back(name);
      if (name == request.camera) chosen = cameras[i];
    }
    if (!chosen) {
      std::string known;
      for (const auto& n : names) known += " " + n;
      throw UsageError("--camera " + request.camera + ": the experiment's <osmesa> has no such camera" +
                       (known.empty() ? std::string(" (it has none)") : "; it has:" + known));
    }
    for (XMLElement* c : cameras)
      if (c != chosen) osmesa->DeleteChild(c);
  }

  // --overlays: name or name=value items into <overlays>.
  if (!request.overlays.empty()) {
    XMLElement* overlays = osmesa->FirstChildElement("overlays");
    if (!overlays) overlays = osmesa->InsertNewChildElement("overlays");
    std::stringstream items(request.overlays);
    std::string item;
    while (std::getline(items, item, ',')) {
      if (item.empty()) continue;
      const auto eq = item.find('=');
      const std::string name = item.substr(0, eq);
      if (name == "trails") {
        if (eq == std::string::npos) throw UsageError("--overlays: trails needs a length, e.g. trails=20");
        ParseNumber<unsigned>("--overlays trails", item.substr(eq + 1));
        overlays->SetAttribute("trails", item.substr(eq + 1).c_str());
      } else if (name == "ids" || name == "rays" || name == "rab" || name == "fsm") {
        overlays->SetAttribute(name.c_str(), eq == std::string::npos ? "true" : item.substr(eq + 1).c_str());
      } else {
        throw UsageError("--overlays: unknown overlay '" + name + "' (known: ids, trails=N, rays, rab, fsm)");
      }
    }
  }
}

int Render(const std::vector<std::string>& args) {
  std::string file;
  RenderRequest request;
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
    else if (a == "--out") request.out = value();
    else if (a == "--width" || a == "--height") {
      const unsigned v = ParseNumber<unsigned>(a, value());
      if (v < 16 || v > 8192) throw UsageError(a + " expects 16 to 8192 pixels");
      (a == "--width" ? request.width : request.height) = v;
    } else if (a == "--camera") request.camera = value();
    else if (a == "--overlays") request.overlays = value();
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
  if (request.out.empty()) throw UsageError("render needs --out FILE.png");
  if (const std::string why = WhyNotWritable(request.out); !why.empty())
    throw InputError("cannot write --out " + request.out + ": " + why);

  // The plugin is optional (built only where OSMesa is): say so plainly rather than as an
  // unknown element of the file.
  {
    sim::Simulation probe;
    sim::RegisterBuiltinEntities(probe.Registry());
    probe.Loader().LoadCorePlugins();
    if (!probe.Registry().Find("visualization", "osmesa"))
      throw InputError("render needs the osmesa visualization plugin, which is not installed (it is built when "
                       "Mesa's OSMesa and libpng are present: run scripts/setup, then rebuild)");
  }

  ConfigDocument doc = ConfigDocument::LoadFile(file);
  for (const auto& o : overrides) doc.ApplyOverride(o);
  sim::TranslateArgos3AndNotify(doc, !quiet);
  PrepareRenderDocument(doc, request);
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
                file.c_str(), std::filesystem::absolute(request.out).string().c_str());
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

void PrintEntry(const PluginInfo& info, bool detail) {
  std::printf("  %-40s %s\n", info.name.c_str(), info.short_description.c_str());
  if (!detail) return;
  std::printf("      kind: %s\n      library: %s\n", info.kind.c_str(), info.library.c_str());
  if (!info.author.empty()) std::printf("      author: %s\n", info.author.c_str());
  if (!info.robots.empty()) {
    std::printf("      robots:");
    for (const auto& r : info.robots) std::printf(" %s", r.c_str());
    std::printf("\n");
  }
  if (!info.long_description.empty()) std::printf("      %s\n", info.long_description.c_str());
  if (!info.parameters.empty()) {
    std::printf("      parameters:\n");
    for (const auto& p : info.parameters)
      std::printf("        %-22s %-8s default %-8s %-6s %s\n", p.name.c_str(), p.type.c_str(),
                  p.default_value.empty() ? "(required)" : p.default_value.c_str(), p.unit.c_str(),
                  p.doc.c_str());
  }
  if (info.open_parameters) std::printf("      (also takes the parameters of its behaviors)\n");
}

int Query(const std::vector<std::string>& args) {
  if (args.size() > 1) throw UsageError("query takes at most one argument");
  sim::Simulation simulation;
  sim::RegisterBuiltinEntities(simulation.Registry());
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
  const char* kinds[] = {"controller", "sensor", "actuator", "physics_engine", "entity", "loop_functions", "visualization"};
  bool is_kind = filter.empty();
  for (const char* k : kinds)
    if (filter == k) is_kind = true;
  int shown = 0;
  for (const char* kind : kinds) {
    if (is_kind && !filter.empty() && filter != kind) continue;
    bool header = false;
    for (const auto* e : all) {
      if (e->info.kind != kind) continue;
      const bool match = is_kind || e->info.name == filter || e->info.name.rfind(filter + ":", 0) == 0 ||
                         std::find(e->info.robots.begin(), e->info.robots.end(), filter) != e->info.robots.end() ||
                         (filter == "footbot" && std::find(e->info.robots.begin(), e->info.robots.end(), "foot-bot") != e->info.robots.end()) ||
                         e->info.name == filter + "-bot";
      if (!match) continue;
      if (!header) std::printf("%s:\n", kind);
      header = true;
      PrintEntry(e->info, !is_kind || !filter.empty());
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
  try {
    if (args.empty()) {
      PrintHelp(stderr);
      return 2;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "--help" || command == "-h" || command == "help") {
      PrintHelp(stdout);
      return 0;
    }
    if (command == "--version") {
      std::printf("swarmanoid %s (plugin ABI %d)\n", SWARMANOID_VERSION, swarmanoid::kPluginAbiVersion);
      return 0;
    }
    if (command == "run") return Run(rest);
    if (command == "batch") return cli::Batch(rest);
    if (command == "query") return Query(rest);
    if (command == "render") return Render(rest);
    if (command == "argos3") return Argos3(rest);
    throw UsageError("unknown command '" + command + "' (see swarmanoid --help)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "swarmanoid: %s\n", e.what());
    return 2;
  } catch (const swarmanoid::LogicError& e) {
    std::fprintf(stderr, "swarmanoid: internal error (please report it): %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmanoid: error: %s\n", e.what());
    return 1;
  }
}
