// Ctrl-C (SIGINT) or SIGTERM on `swarmanoid run`: the tick in progress ends, the outputs are
// flushed in whole lines (as NAME.partial: the earlier NAME stays), the result says
// "interrupted", a message says so, and the exit status is 130. Tested by signalling a child.
#include <signal.h>

#include <algorithm>
#include <thread>

#include "integration/real_robot/hil_support.h"
#include "integration/reliability/reliability_support.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::reliability;

namespace {

// A long run: four foot-bots for 10^6 ticks, every pose every tick.
std::string LongRun() {
  return R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework><experiment length="100000" ticks_per_second="10" random_seed="5"/></framework>
  <controllers>
    <test_wheels_controller id="wc" library="libtest_controllers">
      <actuators><differential_steering/><leds/></actuators><params left="5" right="8" color="green"/>
    </test_wheels_controller>
  </controllers>
  <arena size="4,4,1" center="0,0,0.5">
    <foot-bot id="fb0"><body position="-1,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb1"><body position="1,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb2"><body position="0,1,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb3"><body position="0,-1,0"/><controller config="wc"/></foot-bot>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization><text file="poses.csv" period="1"/></visualization>
</swarmanoid-configuration>
)";
}

// The size of the run's temporary poses file (0 while there is none).
std::uintmax_t TemporarySize(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(".tmp-", 0) == 0) return fs::file_size(e.path(), ec);
  return 0;
}

}  // namespace

TEST_CASE("interrupt: SIGINT and SIGTERM end the tick, keep whole lines, write the result, and exit 130") {
  for (const int signal : {SIGINT, SIGTERM}) {
    const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
    INFO(name);
    const fs::path dir = ScratchDir("interrupt_" + name);
    WriteText(dir / "run.xml", LongRun());
    WriteText(dir / "poses.csv", "an earlier result\n");
    hil::Process run({SWARMANOID_CLI, "run", (dir / "run.xml").string(), "--out", dir.string(), "--result",
                      (dir / "r.json").string(), "--quiet"},
                     (dir / "log").string());
    REQUIRE(run.Started());
    // Running: its output has passed the first buffer's worth.
    for (int i = 0; i < 6000 && TemporarySize(dir) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    REQUIRE(TemporarySize(dir) > 0);
    run.Signal(signal);
    const int status = run.Wait(60);
    const std::string log = run.Output();
    INFO(log);
    CHECK(status == 130);

    // The result: interrupted, at the tick the outputs end with.
    const std::string result = ReadFile((dir / "r.json").string());
    CHECK_THAT(result, ContainsSubstring("\"status\":\"interrupted\""));
    CHECK_THAT(result, ContainsSubstring("interrupted by " + name));
    const auto at = result.find("\"ticks\":");
    REQUIRE(at != std::string::npos);
    const long ticks = std::stol(result.substr(at + 8));
    CHECK(ticks > 0);
    CHECK(ticks < 1000000);
    CHECK_THAT(log, ContainsSubstring("swarmanoid: interrupted by " + name + " after tick " + std::to_string(ticks) +
                                      " of 1000000; earlier outputs are left as they were; this run's, in whole "
                                      "lines up to that tick:\n  " + (dir / "poses.csv.partial").string()));

    // The earlier result is kept; this run's is whole: 4 rows for every tick 0..ticks.
    CHECK(ReadFile((dir / "poses.csv").string()) == "an earlier result\n");
    std::istringstream partial(ReadFile((dir / "poses.csv.partial").string()));
    std::string line;
    std::getline(partial, line);
    CHECK(line == "tick,id,type,x,y,z,yaw,leds");
    long rows = 0, last = -1;
    while (std::getline(partial, line)) {
      CHECK(std::count(line.begin(), line.end(), ',') == 7);
      last = std::stol(line.substr(0, line.find(',')));
      ++rows;
    }
    CHECK(last == ticks);
    CHECK(rows == 4 * (ticks + 1));
  }
}
