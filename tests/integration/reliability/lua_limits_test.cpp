// A Lua script cannot outlast its limits: the instruction limit and the memory limit are not
// ordinary errors that pcall, xpcall, coroutine.resume or load's reader could catch, __gc
// finalizers (which Lua runs with hooks off) are refused, all scripts together have a memory
// limit besides each one's, and a call stuck in Lua's C library meets the watchdog. Each case
// stops the run within a bounded time, naming the robot and the script.
#include <catch2/generators/catch_generators.hpp>

#include <chrono>

#include "integration/lua/lua_test_helpers.h"
#include "integration/reliability/reliability_support.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::reliability;

namespace {

const std::string kLimits = "tests/bad_inputs/scripts/limits.lua";  // from the repository root

// The message of the first failing step, and how long the step took (s).
std::string StepError(sim::Simulation& s, double* seconds) {
  const auto start = std::chrono::steady_clock::now();
  try {
    s.Step();
  } catch (const InputError& e) {
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e.what();
  }
  FAIL("expected the step to fail");
  return "";
}

}  // namespace

TEST_CASE("lua limits: loops and allocations behind pcall, xpcall, coroutines, load and __close stop the run") {
  struct Case {
    const char* name;
    const char* message;
  };
  const Case c = GENERATE(Case{"pcall_loop", "script exceeded 20000000 instructions in step"},
                          Case{"xpcall_loop", "script exceeded 20000000 instructions in step"},
                          Case{"resume_loop", "script exceeded 20000000 instructions in step"},
                          Case{"load_reader_loop", "script exceeded 20000000 instructions in step"},
                          Case{"close_loop", "script exceeded 20000000 instructions in step"},
                          Case{"pcall_alloc", "memory limit of 64 MB exceeded in step"},
                          Case{"xpcall_alloc", "memory limit of 64 MB exceeded in step"},
                          Case{"wrap_alloc", "memory limit of 64 MB exceeded in step"});
  INFO(c.name);
  auto s = Load(lua::LuaExperiment(kLimits, std::string("case=\"") + c.name + "\" when=\"step\"", 2).Text());
  double seconds = 0;
  const std::string message = StepError(*s, &seconds);
  CHECK_THAT(message, ContainsSubstring("tick 1, robot fb0"));
  CHECK_THAT(message, ContainsSubstring("limits.lua"));
  CHECK_THAT(message, ContainsSubstring(c.message));
  CHECK_THAT(message, ContainsSubstring("(robot fb0)"));
  // Bounded: one limit's worth of work (about a second here), not for ever.
  CHECK(seconds < 60);
  // The script stays stopped: the next call fails the same way at once.
  double again = 0;
  CHECK_THAT(StepError(*s, &again), ContainsSubstring(c.message));
  CHECK(again < 0.1);
}

TEST_CASE("lua limits: scripts may not set __gc finalizers (they would run with no limit)") {
  const std::string which = GENERATE(std::string("gc_loop"), std::string("gc_alloc"));
  const std::string message =
      LoadError(lua::LuaExperiment(kLimits, "case=\"" + which + "\" when=\"load\"").Text());
  CHECK_THAT(message, ContainsSubstring("test.xml:3: <lua_controller>: robot 'fb0': the controller's Init failed: "));
  CHECK_THAT(message, ContainsSubstring("limits.lua:"));
  CHECK_THAT(message, ContainsSubstring("setmetatable: __gc finalizers are not available to robot scripts"));
  CHECK_THAT(message, ContainsSubstring("(robot fb0)"));
}

TEST_CASE("lua limits: all scripts together have a memory limit besides each one's") {
  const fs::path dir = ScratchDir("lua_together");
  // Eight robots holding 10 MB each, under a limit of 48 MB for all: the fifth cannot.
  Experiment e = lua::LuaExperiment(lua::kSource + "/tests/bad_inputs/scripts/together.lua", "mb=\"10\"", 8);
  e.arena_attributes = R"(size="6,6,1" center="0,0,0.5")";  // eight robots in a row, 0.5 m apart
  WriteText(dir / "together.xml", e.Text());
  const CliResult r = Swarmanoid("run " + (dir / "together.xml").string() + " --out " + dir.string() + " --quiet",
                                 "SWARMANOID_LUA_MEMORY_MB=48");
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("together.lua: the memory limit of all Lua scripts together (48 MB) exceeded in "
                                      "the main chunk (robot fb4)"));
  // Within the default limit the same experiment runs.
  const CliResult ok = Swarmanoid("run " + (dir / "together.xml").string() + " --out " + dir.string() + " --quiet");
  INFO(ok.err);
  CHECK(ok.status == 0);
}

TEST_CASE("lua limits: a call stuck in Lua's C library meets the watchdog, which names the robot and the script") {
  const fs::path dir = ScratchDir("lua_watchdog");
  Experiment e = lua::LuaExperiment(lua::kSource + "/" + kLimits, "case=\"pattern\" when=\"step\"");
  e.extra = "<visualization><text file=\"poses.csv\"/></visualization>";
  WriteText(dir / "pattern.xml", e.Text());
  WriteText(dir / "poses.csv", "an earlier result\n");
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = Swarmanoid("run " + (dir / "pattern.xml").string() + " --out " + dir.string() + " --quiet",
                                 "SWARMANOID_LUA_WATCHDOG_S=1");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("swarmanoid: error: robot fb0 (" + lua::kSource + "/" + kLimits +
                                      "): a call into the script (step) has run for"));
  CHECK_THAT(r.err, ContainsSubstring("the run is stopped"));
  CHECK(seconds < 30);
  // The earlier result is left as it was.
  CHECK(ReadFile((dir / "poses.csv").string()) == "an earlier result\n");
}
