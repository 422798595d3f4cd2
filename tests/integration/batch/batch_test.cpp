// swarmanoid run --result and swarmanoid batch: one result file per run, a summary, resume,
// failed runs marked while the others go on.
#include <fstream>

#include "integration/harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
namespace fs = std::filesystem;

namespace {

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A small experiment whose loop functions stop it at tick 20 and report results.
std::string MetricsExperiment(const std::string& controller = "wc") {
  Experiment e;
  e.framework = R"(<framework><experiment length="0" ticks_per_second="10" random_seed="1"/></framework>)";
  e.controllers = R"(<controllers>
  <footbot_diffusion_controller id="wc" library="libfootbot_diffusion">
    <actuators><differential_steering/><leds/></actuators><sensors><footbot_proximity/></sensors>
  </footbot_diffusion_controller>
  <test_throwing_controller id="tc" library="libtest_controllers"><params throw_at="7"/></test_throwing_controller>
</controllers>)";
  e.arena = R"(<distribute><position method="uniform" min="-1.5,-1.5,0" max="1.5,1.5,0"/>
<orientation method="uniform" min="0,0,0" max="360,0,0"/>
<entity quantity="5"><foot-bot id="fb"><controller config=")" + controller + R"("/></foot-bot></entity></distribute>)";
  e.extra = R"(<loop_functions library="libbatch_loop_functions" label="test_metrics_loop_functions" stop_at="20"/>
<visualization><text file="poses.csv" period="10"/></visualization>)";
  return e.Text();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("run --result writes the outcome and the loop functions' results") {
  const fs::path dir = Fresh("swarmanoid_result_test");
  { std::ofstream(dir / "m.xml") << MetricsExperiment(); }
  std::string output;
  REQUIRE(RunCli("run " + (dir / "m.xml").string() + " --out " + dir.string() + " --seed 4 --quiet --result " + (dir / "r.json").string() +
                     " --set visualization/text/@file=" + (dir / "p.csv").string(), &output) == 0);
  const std::string json = ReadFile((dir / "r.json").string());
  CHECK_THAT(json, ContainsSubstring("\"status\":\"ok\""));
  CHECK_THAT(json, ContainsSubstring("\"seed\":4"));
  CHECK_THAT(json, ContainsSubstring("\"ticks\":20"));
  CHECK_THAT(json, ContainsSubstring("\"finished_by_loop_functions\":true"));
  CHECK_THAT(json, ContainsSubstring("\"stopped_at\":20"));
  CHECK_THAT(json, ContainsSubstring("\"mean_x\":"));
  // A failing run leaves a failed result with the message.
  { std::ofstream(dir / "f.xml") << MetricsExperiment("tc"); }
  CHECK(RunCli("run " + (dir / "f.xml").string() + " --out " + dir.string() + " --quiet --result " + (dir / "f.json").string() +
                   " --set visualization/text/@file=" + (dir / "p.csv").string(), &output) == 1);
  const std::string failed = ReadFile((dir / "f.json").string());
  CHECK_THAT(failed, ContainsSubstring("\"status\":\"failed\""));
  CHECK_THAT(failed, ContainsSubstring("tick 7, robot fb0"));
}

TEST_CASE("batch runs every seed, writes a summary, resumes, and marks failed runs") {
  const fs::path dir = Fresh("swarmanoid_batch_test");
  { std::ofstream(dir / "m.xml") << MetricsExperiment(); }
  const std::string base = "batch " + (dir / "m.xml").string() + " --jobs 2 --seed-base 10 --out " + (dir / "out").string();
  std::string output;
  REQUIRE(RunCli(base + " --runs 4", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("4/4 runs done, 0 failed"));
  auto summary = Lines(ReadFile((dir / "out" / "summary.csv").string()));
  REQUIRE(summary.size() == 5);
  CHECK(summary[0] == "run,seed,status,ticks,robots,wall_s,finished_by,mean_x,stopped_at,error");
  for (int k = 0; k < 4; ++k) {
    INFO(summary[k + 1]);
    CHECK(summary[k + 1].rfind(std::to_string(k) + "," + std::to_string(10 + k) + ",ok,20,5,", 0) == 0);
    CHECK(fs::exists(dir / "out" / "runs" / ("run_0000" + std::to_string(k) + ".json")));
    // Every run has its own working folder: outputs never collide.
    CHECK(fs::exists(dir / "out" / "runs" / ("run_0000" + std::to_string(k)) / "poses.csv"));
  }
  // Different seeds, different outcomes.
  CHECK(summary[1].substr(summary[1].find(",loop_functions,")) != summary[2].substr(summary[2].find(",loop_functions,")));

  // Resume: a rerun with more runs does only the new ones; a deleted result is redone.
  fs::remove(dir / "out" / "runs" / "run_00001.json");
  REQUIRE(RunCli(base + " --runs 6", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("3 runs done before (0 of them failed), 3 to go"));
  const auto resumed = Lines(ReadFile((dir / "out" / "summary.csv").string()));
  REQUIRE(resumed.size() == 7);
  // The redone run gives the same outcome (everything but its wall time).
  auto without_wall = [](const std::string& row) {
    std::vector<std::string> cells;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    cells.erase(cells.begin() + 5);
    std::string out;
    for (const auto& c : cells) out += c + ",";
    return out;
  };
  CHECK(without_wall(resumed[2]) == without_wall(summary[2]));

  // A batch whose runs fail goes on and marks each; exit status 1.
  { std::ofstream(dir / "f.xml") << MetricsExperiment("tc"); }
  REQUIRE(RunCli("batch " + (dir / "f.xml").string() + " --runs 3 --jobs 2 --out " + (dir / "failed").string(), &output) == 1);
  CHECK_THAT(output, ContainsSubstring("3/3 runs done, 3 failed"));
  const auto failed = Lines(ReadFile((dir / "failed" / "summary.csv").string()));
  REQUIRE(failed.size() == 4);
  for (int k = 1; k <= 3; ++k) CHECK_THAT(failed[k], ContainsSubstring(",failed,") && ContainsSubstring("boom at tick 7"));
}

TEST_CASE("batch refuses a bad command line") {
  std::string output;
  CHECK(RunCli("batch experiments/diffusion.xml --out /tmp/x", &output) == 2);
  CHECK_THAT(output, ContainsSubstring("batch needs --runs N"));
  CHECK(RunCli("batch experiments/diffusion.xml --runs 2", &output) == 2);
  CHECK_THAT(output, ContainsSubstring("batch needs --out DIR"));
  CHECK(RunCli("batch /nonexistent.xml --runs 2 --out /tmp/x", &output) == 1);
  CHECK_THAT(output, ContainsSubstring("/nonexistent.xml: cannot read the experiment file"));
}
