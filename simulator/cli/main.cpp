// The swarmanoid command: run an experiment, list plugins.
#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "common/logging/log.h"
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
      --quiet            print nothing but errors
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

int Run(const std::vector<std::string>& args) {
  std::string file;
  sim::RunOptions options;
  std::vector<std::string> overrides;
  bool quiet = false;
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
    else if (a == "--quiet") quiet = true;
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a + " (see swarmanoid --help)");
    else if (file.empty()) file = a;
    else throw UsageError("more than one experiment file given");
  }
  if (file.empty()) throw UsageError("run needs an experiment file");

  ConfigDocument doc = ConfigDocument::LoadFile(file);
  for (const auto& o : overrides) doc.ApplyOverride(o);
  sim::Simulation simulation;
  simulation.Load(doc, options);
  if (simulation.MaxTicks() == 0 && !simulation.GetLoopFunctions())
    throw InputError(file + ": the experiment has length 0 and no loop functions to stop it; set "
                     "<experiment length> or pass --ticks");

  const bool progress = !quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  while (!simulation.IsFinished()) {
    simulation.Step();
    if (progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last > std::chrono::seconds(1)) {
        last = now;
        std::fprintf(stderr, "\r  tick %llu / %llu", static_cast<unsigned long long>(simulation.Tick()),
                     static_cast<unsigned long long>(simulation.MaxTicks()));
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  simulation.Finish();
  if (progress && wall > 1.0) std::fprintf(stderr, "\r%40s\r", "");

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
      std::fputs(kHelp, stderr);
      return 2;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "--help" || command == "-h" || command == "help") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (command == "--version") {
      std::printf("swarmanoid %s (plugin ABI %d)\n", SWARMANOID_VERSION, swarmanoid::kPluginAbiVersion);
      return 0;
    }
    if (command == "run") return Run(rest);
    if (command == "query") return Query(rest);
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
