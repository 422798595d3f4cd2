// Faults during a run, through the command line: a controller that throws, loop functions that
// throw, an output device that is full. Each stops the run with one clear message naming the
// tick and the culprit, keeps what was written before the fault (as NAME.partial: an earlier NAME
// is left as it was), and exits with status 1.
// (A HIL peer that disconnects: tests/integration/real_robot/hil_run_test.cpp and the test at
// the end of this file.)
#include <algorithm>

#include "integration/reliability/reliability_support.h"

using namespace swarmanoid::testing;
using namespace swarmanoid::testing::reliability;

namespace {

// Four foot-bots driving in circles; text output every tick into `csv`; `extra` goes after
// <controllers> (loop functions).
std::string FaultExperiment(const std::string& controller, const std::string& csv, const std::string& extra = "",
                       const std::string& text_attributes = "") {
  return R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework>
    <system threads="2"/>
    <experiment length="2" ticks_per_second="10" random_seed="5"/>
  </framework>
  <controllers>
    <test_wheels_controller id="wc" library="libtest_controllers">
      <actuators><differential_steering/><leds/></actuators>
      <params left="5" right="8" color="green"/>
    </test_wheels_controller>
    <test_throwing_controller id="tc" library="libtest_controllers"><params throw_at="5"/></test_throwing_controller>
  </controllers>
)" + extra + R"(
  <arena size="4,4,1" center="0,0,0.5">
    <foot-bot id="fb0"><body position="-1,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb1"><body position="1,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb2"><body position="0,1,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb3"><body position="0,-1,0"/><controller config=")" + controller + R"("/></foot-bot>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization><text file=")" + csv + R"(" period="1")" + text_attributes + R"(/></visualization>
</swarmanoid-configuration>
)";
}

// The last tick with rows in a text output (-1 if none), checking that every row is whole.
long LastTick(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  long last = -1;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    CHECK(std::count(line.begin(), line.end(), ',') == 7);
    last = std::stol(line.substr(0, line.find(',')));
  }
  return last;
}

// Exactly one error message, on stderr.
void CheckOneMessage(const CliResult& r, const std::string& message) {
  INFO("stderr: " << r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("swarmanoid: error: " + message));
  std::size_t count = 0;
  for (std::size_t at = r.err.find("swarmanoid: error:"); at != std::string::npos;
       at = r.err.find("swarmanoid: error:", at + 1))
    ++count;
  CHECK(count == 1);
  CHECK_FALSE(HasSanitizerReport(r.err));
}

}  // namespace

TEST_CASE("faults: a controller that throws stops the run at its tick and keeps the output so far") {
  const fs::path dir = ScratchDir("controller_throws");
  const fs::path csv = dir / "poses.csv";
  WriteText(dir / "run.xml", FaultExperiment("tc", csv.string()));
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --quiet");
  CheckOneMessage(r, "tick 5, robot fb3 (controller 'tc'), control step: boom at tick 5");
  // Ticks 0 to 4 were written (and flushed) before tick 5 failed.
  CHECK(LastTick(ReadFile(csv.string() + ".partial")) == 4);
  CHECK_FALSE(fs::exists(csv));
}

TEST_CASE("faults: loop functions that throw stop the run, naming the phase, and keep the output so far") {
  const fs::path dir = ScratchDir("loop_functions_throw");
  struct Case {
    std::string where, message;
    long last_tick;
  };
  for (const Case& c : {Case{"pre_step", "tick 5, loop functions PreStep: loop functions failed at tick 5 (on purpose)", 4},
                        Case{"post_step", "tick 5, loop functions PostStep: loop functions failed at tick 5 (on purpose)", 4},
                        Case{"destroy", "cannot write the metrics (on purpose)", 20}}) {
    DYNAMIC_SECTION(c.where) {
      const fs::path csv = dir / (c.where + ".csv");
      const fs::path xml = dir / (c.where + ".xml");
      WriteText(xml, FaultExperiment("wc", csv.string(),
                                R"(  <loop_functions library="libtest_loop_functions" label="test_throwing_loop_functions" throw_at="5" where=")" +
                                    c.where + R"("/>)"));
      const CliResult r = Swarmanoid("run " + xml.string() + " --out " + dir.string() + " --quiet");
      CheckOneMessage(r, c.message);
      CHECK(LastTick(ReadFile(csv.string() + ".partial")) == c.last_tick);
    }
  }
}

TEST_CASE("faults: a full disk stops the run with the file's name, whenever the write fails") {
  const fs::path dir = ScratchDir("disk_full");
  // /dev/full accepts the open and fails every write with ENOSPC. Small outputs sit in the
  // stdio buffer until the file is closed: the failure must surface then too.
  SECTION("poses, a few rows (the failure comes at the close)") {
    WriteText(dir / "small.xml", FaultExperiment("wc", "/dev/full"));
    const CliResult r = Swarmanoid("run " + (dir / "small.xml").string() + " --out " + dir.string() +
                                   " --allow-output-anywhere --quiet --ticks 3");
    CheckOneMessage(r, "cannot write to /dev/full");
    CHECK_THAT(r.err, ContainsSubstring("No space left on device"));
  }
  SECTION("poses, many rows (the failure comes during the run)") {
    WriteText(dir / "large.xml", FaultExperiment("wc", "/dev/full"));
    const CliResult r = Swarmanoid("run " + (dir / "large.xml").string() + " --out " + dir.string() +
                                   " --allow-output-anywhere --quiet --ticks 2000");
    CheckOneMessage(r, "cannot write to /dev/full");
    CHECK_THAT(r.err, ContainsSubstring("No space left on device"));
  }
  SECTION("FSM states") {
    WriteText(dir / "states.xml", FaultExperiment("wc", (dir / "poses.csv").string(), "", R"( states_file="/dev/full")"));
    const CliResult r = Swarmanoid("run " + (dir / "states.xml").string() + " --out " + dir.string() +
                                   " --allow-output-anywhere --quiet --ticks 3");
    CheckOneMessage(r, "cannot write to /dev/full");
  }
}

TEST_CASE("faults: a run that succeeds exits 0 and writes every tick (the control case)") {
  const fs::path dir = ScratchDir("control");
  const fs::path csv = dir / "poses.csv";
  WriteText(dir / "run.xml", FaultExperiment("wc", csv.string()));
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --quiet");
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(LastTick(ReadFile(csv.string())) == 20);
}
