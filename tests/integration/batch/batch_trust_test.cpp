// swarmanoid batch keeps a folder's results honest: a resume with another experiment, other
// options or another build is refused (DIR/manifest.json says what it was started with);
// failed runs keep the exit status non-zero and are named with the way to rerun them; seeds stay
// exact; a full disk fails runs, not the batch; children die with the batch and a second batch
// on the same folder refuses to start; a closed pipe on its output does not kill it.
#include <signal.h>

#include <thread>

#include "common/utility/csv.h"
#include "integration/real_robot/hil_support.h"
#include "integration/reliability/reliability_support.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::reliability;

namespace {

// Three foot-bots for `length` s; a Lua controller running `script` when given, else fixed
// wheel speeds; poses every tick to poses.csv.
std::string Small(const std::string& length = "2", const std::string& script = "") {
  const std::string controller =
      script.empty() ? R"(<test_wheels_controller id="c" library="libtest_controllers">
      <actuators><differential_steering/><leds/></actuators><params left="5" right="8"/>
    </test_wheels_controller>)"
                     : R"(<lua_controller id="c" script=")" + script + R"("><actuators><differential_steering/></actuators></lua_controller>)";
  return R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework><experiment length=")" + length + R"(" ticks_per_second="10" random_seed="5"/></framework>
  <controllers>
    )" + controller + R"(
  </controllers>
  <arena size="4,4,1" center="0,0,0.5">
    <distribute><position method="uniform" min="-1.5,-1.5,0" max="1.5,1.5,0"/><orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="3"><foot-bot id="fb"><controller config="c"/></foot-bot></entity></distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization><text file="poses.csv" period="1"/></visualization>
</swarmanoid-configuration>
)";
}

std::vector<std::vector<std::string>> Summary(const fs::path& out) {
  const std::string text = ReadFile((out / "summary.csv").string());
  std::vector<std::vector<std::string>> rows;
  std::size_t pos = 0;
  std::vector<std::string> fields;
  while (ReadCsvRecord(text, pos, fields)) rows.push_back(fields);
  return rows;
}

bool Alive(pid_t pid) { return kill(pid, 0) == 0; }

// The children of `parent` (from /proc).
std::vector<pid_t> Children(pid_t parent) {
  std::vector<pid_t> children;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(ReadFile((e.path() / "stat").string()));
    std::string pid, comm, state;
    long ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid == parent) children.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return children;
}

}  // namespace

TEST_CASE("batch trust: a resume with another experiment or other options is refused, saying what differs") {
  const fs::path dir = ScratchDir("manifest");
  WriteText(dir / "m.xml", Small());
  const std::string base = "batch " + (dir / "m.xml").string() + " --jobs 2 --out " + (dir / "out").string();
  REQUIRE(Swarmanoid(base + " --runs 2").status == 0);
  CHECK(fs::exists(dir / "out" / "manifest.json"));
  // More runs, other jobs: a resume.
  CliResult r = Swarmanoid(base + " --runs 3 --jobs 1");
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.err, ContainsSubstring("2 runs done before (0 of them failed), 1 to go"));
  // Other options: refused, each difference named.
  r = Swarmanoid(base + " --runs 3 --ticks 7 --set arena/@size=5,5,1");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("was started with another experiment, other options or another build"));
  CHECK_THAT(r.err, ContainsSubstring("--ticks: (the file's length) then, 7 now"));
  CHECK_THAT(r.err, ContainsSubstring("--set: (none) then, --set arena/@size=5,5,1 now"));
  r = Swarmanoid(base + " --runs 3 --seed-base 9");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("--seed-base: 1 then, 9 now"));
  // The experiment file changed.
  WriteText(dir / "m.xml", Small("3"));
  r = Swarmanoid(base + " --runs 3");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("experiment hash: "));
  CHECK_THAT(r.err, ContainsSubstring("(the experiment file " + (dir / "m.xml").string() + " changed since"));
  // Nothing was mixed in: three results of the first experiment.
  const auto rows = Summary(dir / "out");
  REQUIRE(rows.size() == 4);
  for (std::size_t k = 1; k < rows.size(); ++k) CHECK(rows[k][3] == "20");
}

TEST_CASE("batch trust: failed runs keep the exit status at 1 and are named, until --retry-failed fixes them") {
  const fs::path dir = ScratchDir("retry");
  // The controller's script is missing at first: every run fails; creating it is the fix (the
  // experiment file, the options and the build stay the same).
  const fs::path script = dir / "later.lua";
  WriteText(dir / "m.xml", Small("1", script.string()));
  const std::string base = "batch " + (dir / "m.xml").string() + " --runs 3 --jobs 2 --out " + (dir / "out").string();
  CliResult r = Swarmanoid(base);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("3 of them failed (run_00000, run_00001, run_00002"));
  CHECK_THAT(r.err, ContainsSubstring("rerun them with the same command and --retry-failed"));
  // The same command again does nothing, and says so: still status 1.
  r = Swarmanoid(base);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("3 runs done before (3 of them failed), 0 to go"));
  CHECK_THAT(r.err, ContainsSubstring("--retry-failed"));
  WriteText(script, "function step() end\n");
  r = Swarmanoid(base + " --retry-failed");
  INFO(r.err);
  CHECK(r.status == 0);
  const auto rows = Summary(dir / "out");
  REQUIRE(rows.size() == 4);
  for (std::size_t k = 1; k < rows.size(); ++k) CHECK(rows[k][2] == "ok");
}

TEST_CASE("batch trust: seeds above 2^53 stay exact in the results and the summary") {
  const fs::path dir = ScratchDir("seeds");
  WriteText(dir / "m.xml", Small("0.5"));
  const std::string seed_base = "18446744073709550000";  // 2^64 - 1616
  REQUIRE(Swarmanoid("batch " + (dir / "m.xml").string() + " --runs 3 --jobs 2 --seed-base " + seed_base + " --out " +
                     (dir / "out").string())
              .status == 0);
  const auto rows = Summary(dir / "out");
  REQUIRE(rows.size() == 4);
  CHECK(rows[1][1] == "18446744073709550000");
  CHECK(rows[2][1] == "18446744073709550001");
  CHECK(rows[3][1] == "18446744073709550002");
  CHECK_THAT(ReadFile((dir / "out" / "runs" / "run_00002.json").string()), ContainsSubstring("\"seed\":18446744073709550002,"));
}

TEST_CASE("batch trust: outputs past a size limit (ulimit -f) fail their runs, and the batch goes on") {
  const fs::path dir = ScratchDir("batch_fsize");
  WriteText(dir / "m.xml", Small("60"));  // 600 ticks x 3 robots: ~100 KB of poses per run
  const CliResult r = Swarmanoid("batch " + (dir / "m.xml").string() + " --runs 3 --jobs 2 --out " + (dir / "out").string(),
                                 "sh -c 'ulimit -f 64; exec \"$0\" \"$@\"'");
  INFO(r.err);
  CHECK(r.status == 1);
  const auto rows = Summary(dir / "out");
  REQUIRE(rows.size() == 4);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    CHECK(rows[k][2] == "failed");
    CHECK_THAT(rows[k].back(), ContainsSubstring("poses.csv: File too large"));
  }
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir / "out", ec))
    CHECK(e.path().filename().string().rfind(".tmp-", 0) != 0);
}

TEST_CASE("batch trust: a full disk fails the runs it stops, cleans their temporaries, and the summary is written") {
  const fs::path dir = ScratchDir("batch_tmpfs");
  const fs::path disk = dir / "disk";
  fs::create_directories(disk);
  if (std::system(("unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " + disk.string() + "' > /dev/null 2>&1").c_str()) != 0)
    SKIP("cannot mount a tmpfs here (needs root or user namespaces): see the ulimit -f test");
  WriteText(dir / "m.xml", Small("60"));
  const std::string script = "mount -t tmpfs -o size=160k tmpfs " + disk.string() + " && " + SWARMANOID_CLI + " batch " +
                             (dir / "m.xml").string() + " --runs 4 --jobs 2 --out " + (disk / "out").string() + " 2> " +
                             (dir / "err").string() + "; echo $? > " + (dir / "status").string() +
                             "; find " + disk.string() + " -name '.tmp-*' > " + (dir / "temporaries").string() +
                             "; cp " + (disk / "out" / "summary.csv").string() + " " + (dir / "summary.csv").string();
  WriteText(dir / "full.sh", script + "\n");
  REQUIRE(std::system(("unshare -m sh " + (dir / "full.sh").string()).c_str()) == 0);
  INFO(ReadFile((dir / "err").string()));
  CHECK(ReadFile((dir / "status").string()) == "1\n");
  CHECK(ReadFile((dir / "temporaries").string()).empty());
  const auto rows = Summary(dir);
  REQUIRE(rows.size() == 5);  // every run has its row
  int failed = 0;
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k][2] == "failed") {
      ++failed;
      // The run says why, or (when even its result and its log found no room) the batch says it
      // ended without a result.
      CHECK_THAT(rows[k].back(), ContainsSubstring("No space left on device") || ContainsSubstring("without a result"));
    }
  CHECK(failed >= 1);
}

TEST_CASE("batch trust: the children die with the batch (kill -9), and one batch at a time works in a folder") {
  const fs::path dir = ScratchDir("orphans");
  WriteText(dir / "m.xml", Small("100000"));  // runs that would take hours
  hil::Process batch({SWARMANOID_CLI, "batch", (dir / "m.xml").string(), "--runs", "4", "--jobs", "2", "--out",
                      (dir / "out").string()},
                     (dir / "batch.log").string());
  REQUIRE(batch.Started());
  std::vector<pid_t> children;
  for (int i = 0; i < 3000 && children.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    children = Children(batch.Pid());
  }
  REQUIRE(children.size() == 2);

  // A second batch on the same folder refuses to start.
  const CliResult second = Swarmanoid("batch " + (dir / "m.xml").string() + " --runs 4 --out " + (dir / "out").string());
  CHECK(second.status == 1);
  CHECK_THAT(second.err, ContainsSubstring("another batch (process " + std::to_string(batch.Pid()) + ") is working in " +
                                           (dir / "out").string()));

  batch.Signal(SIGKILL);
  batch.Wait(10);
  for (const pid_t child : children) {
    for (int i = 0; i < 500 && Alive(child); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // Reaped by init (or a subreaper), it must at least not run any more.
    const std::string state = ReadFile("/proc/" + std::to_string(child) + "/stat");
    CHECK((state.empty() || state.find(") Z ") != std::string::npos));
  }
  // The lock went with the batch: a new one may start (its run is stopped by the time-out).
  const CliResult after = Swarmanoid("batch " + (dir / "m.xml").string() + " --runs 1 --timeout 1 --out " + (dir / "out").string());
  CHECK_THAT(after.err, !ContainsSubstring("another batch"));
}

TEST_CASE("batch trust: a reader that closes the batch's output (| head) does not kill it") {
  const fs::path dir = ScratchDir("sigpipe");
  WriteText(dir / "m.xml", Small("0.5"));
  const std::string command = "bash -c '" + std::string(SWARMANOID_CLI) + " batch " + (dir / "m.xml").string() +
                              " --runs 6 --jobs 2 --out " + (dir / "out").string() +
                              " 2>&1 | head -c 1 > /dev/null; exit ${PIPESTATUS[0]}'";
  const int status = std::system(command.c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(Summary(dir / "out").size() == 7);
}
