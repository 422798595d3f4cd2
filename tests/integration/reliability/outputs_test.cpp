// No result is lost, overwritten or mixed (docs/reliability.md, "atomic outputs"): outputs are
// opened after the whole file has loaded, written to temporaries that replace earlier files only
// when the run finishes, never onto a file the run reads nor onto one another; a full disk stops
// the run cleanly; an absurd length or a huge value is refused with a short message.
#include <algorithm>
#include <chrono>

#include "integration/reliability/reliability_support.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::reliability;

namespace {

// Four foot-bots, `controller` for fb3 ("wc" drives, "tc" throws at tick 5), `vis` inside
// <visualization>, `length` in seconds at 10 ticks per second.
std::string Runs(const std::string& vis, const std::string& controller = "wc", const std::string& length = "2") {
  return R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework><experiment length=")" + length + R"(" ticks_per_second="10" random_seed="5"/></framework>
  <controllers>
    <test_wheels_controller id="wc" library="libtest_controllers">
      <actuators><differential_steering/><leds/></actuators><params left="5" right="8" color="green"/>
    </test_wheels_controller>
    <test_throwing_controller id="tc" library="libtest_controllers"><params throw_at="5"/></test_throwing_controller>
  </controllers>
  <arena size="4,4,1" center="0,0,0.5">
    <foot-bot id="fb0"><body position="-1,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb1"><body position="1,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb2"><body position="0,1,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb3"><body position="0,-1,0"/><controller config=")" + controller + R"("/></foot-bot>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization>)" + vis + R"(</visualization>
</swarmanoid-configuration>
)";
}

// The last tick with rows (-1 if none), checking every row is whole (8 fields).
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

// Files in `dir` (recursively) whose name starts with ".tmp-": temporaries left behind.
std::vector<std::string> Temporaries(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(".tmp-", 0) == 0) found.push_back(e.path().string());
  return found;
}

// Whether this process may mount a small tmpfs in a private mount namespace (root, or a user
// namespace): the real full-disk test needs one.
bool CanMountTmpfs(const fs::path& dir) {
  const std::string probe = "unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " + dir.string() +
                            "' > /dev/null 2>&1";
  return std::system(probe.c_str()) == 0;
}

}  // namespace

TEST_CASE("outputs: a load error in a later element leaves an earlier result as it was") {
  const fs::path dir = ScratchDir("later_error");
  const std::string good = Runs("<text file=\"poses.csv\"/>");
  WriteText(dir / "run.xml", good);
  REQUIRE(Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --quiet").status == 0);
  const std::string before = ReadFile((dir / "poses.csv").string());
  REQUIRE(LastTick(before) == 20);
  // The same output, then a bad element after it: a second text output of an unknown format.
  WriteText(dir / "run.xml", Runs("<text file=\"poses.csv\"/><text file=\"b.csv\" format=\"xml\"/>"));
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --quiet");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("run.xml:17: <text> attribute 'format': expected csv or jsonl"));
  CHECK(ReadFile((dir / "poses.csv").string()) == before);
  CHECK_FALSE(fs::exists(dir / "b.csv"));
  CHECK(Temporaries(dir).empty());
}

TEST_CASE("outputs: a failed run keeps the earlier result and its own output, in whole lines, as .partial") {
  const fs::path dir = ScratchDir("failed_run");
  WriteText(dir / "ok.xml", Runs("<text file=\"poses.csv\"/>"));
  REQUIRE(Swarmanoid("run " + (dir / "ok.xml").string() + " --out " + dir.string() + " --quiet").status == 0);
  const std::string before = ReadFile((dir / "poses.csv").string());
  WriteText(dir / "fail.xml", Runs("<text file=\"poses.csv\"/>", "tc"));
  const CliResult r = Swarmanoid("run " + (dir / "fail.xml").string() + " --out " + dir.string() + " --quiet");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("tick 5, robot fb3"));
  CHECK_THAT(r.err, ContainsSubstring("the failed run's outputs so far (earlier ones are left as they were):\n  " +
                                      (dir / "poses.csv.partial").string()));
  CHECK(ReadFile((dir / "poses.csv").string()) == before);
  CHECK(LastTick(ReadFile((dir / "poses.csv.partial").string())) == 4);
  CHECK(Temporaries(dir).empty());
}

TEST_CASE("outputs: no output may replace a file the run reads") {
  const fs::path dir = ScratchDir("inputs");
  WriteText(dir / "run.xml", Runs("<text file=\"run.xml\"/>"));
  const std::string xml = ReadFile((dir / "run.xml").string());
  CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string());
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("run.xml:17: <text> attribute 'file': the output \"run.xml\" is the experiment file " +
                                      (dir / "run.xml").string() + ": an output may not replace a file the run reads"));
  CHECK(ReadFile((dir / "run.xml").string()) == xml);

  // A file another attribute names (a Lua script, an image): its element and line are given.
  WriteText(dir / "ctl.lua", "function step() end\n");
  std::string lua = Runs("<text file=\"ctl.lua\"/>");
  lua.replace(lua.find("<test_throwing_controller"), 0,
              "<lua_controller id=\"lc\" script=\"" + (dir / "ctl.lua").string() + "\"/>\n    ");
  WriteText(dir / "lua.xml", lua);
  r = Swarmanoid("run " + (dir / "lua.xml").string() + " --out " + dir.string());
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("the output \"ctl.lua\" is named by <lua_controller> attribute 'script' on line 8"));
  CHECK(ReadFile((dir / "ctl.lua").string()) == "function step() end\n");

  // The command line's outputs too: --result onto the experiment file, or onto another output.
  WriteText(dir / "ok.xml", Runs("<text file=\"poses.csv\"/>"));
  r = Swarmanoid("run " + (dir / "ok.xml").string() + " --out " + dir.string() + " --result " + (dir / "ok.xml").string());
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("--result " + (dir / "ok.xml").string() + ": it is the experiment file"));
  CHECK(ReadFile((dir / "ok.xml").string()) == Runs("<text file=\"poses.csv\"/>"));
  r = Swarmanoid("run " + (dir / "ok.xml").string() + " --out " + dir.string() + " --result " + (dir / "poses.csv").string());
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("it is also written by " + (dir / "ok.xml").string() +
                                      ":17: <text> attribute 'file': two outputs may not share a path"));
}

TEST_CASE("outputs: render --out may not replace the experiment file either") {
  const fs::path dir = ScratchDir("render_input");
  WriteText(dir / "run.xml", Runs(""));
  const std::string xml = ReadFile((dir / "run.xml").string());
  const CliResult r = Swarmanoid("render " + (dir / "run.xml").string() + " --out " + (dir / "run.xml").string());
  CHECK(r.status == 1);
  if (r.err.find("not installed") == std::string::npos)
    CHECK_THAT(r.err, ContainsSubstring("an output may not replace a file the run reads"));
  CHECK(ReadFile((dir / "run.xml").string()) == xml);
}

TEST_CASE("outputs: --result into a missing folder fails at load, before the run") {
  const fs::path dir = ScratchDir("result_folder");
  WriteText(dir / "run.xml", Runs("<text file=\"poses.csv\"/>", "wc", "1000"));
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --result " +
                                 (dir / "missing" / "r.json").string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("--result " + (dir / "missing" / "r.json").string() + ": the folder " +
                                      (dir / "missing").string() + " does not exist"));
  CHECK_FALSE(fs::exists(dir / "poses.csv"));  // the run (10,000 ticks) did not happen
  CHECK(seconds < 20);
}

TEST_CASE("outputs: a text output that fills its disk stops the run cleanly (a real full tmpfs)") {
  const fs::path dir = ScratchDir("tmpfs");
  const fs::path disk = dir / "disk";
  fs::create_directories(disk);
  if (!CanMountTmpfs(disk)) SKIP("cannot mount a tmpfs here (needs root or user namespaces): see the ulimit -f test");
  WriteText(dir / "run.xml", Runs("<text file=\"poses.csv\"/>", "wc", "200"));
  // In a private mount namespace: a 96 KB tmpfs holding an earlier poses.csv, the run, then what
  // is left on the disk, copied out.
  const std::string script = "mount -t tmpfs -o size=96k tmpfs " + disk.string() + " && printf 'earlier\\n' > " +
                             (disk / "poses.csv").string() + " && " + SWARMANOID_CLI + " run " +
                             (dir / "run.xml").string() + " --out " + disk.string() + " --quiet 2> " +
                             (dir / "err").string() + "; echo $? > " + (dir / "status").string() + "; ls -A " +
                             disk.string() + " > " + (dir / "listing").string() + "; cp " + (disk / "poses.csv").string() +
                             " " + (dir / "after.csv").string();
  WriteText(dir / "full.sh", script + "\n");
  REQUIRE(std::system(("unshare -m sh " + (dir / "full.sh").string()).c_str()) == 0);
  const std::string err = ReadFile((dir / "err").string());
  INFO(err);
  CHECK(ReadFile((dir / "status").string()) == "1\n");
  CHECK_THAT(err, ContainsSubstring("cannot write to " + (disk / "poses.csv").string() + ": No space left on device"));
  CHECK(ReadFile((dir / "after.csv").string()) == "earlier\n");  // the earlier result
  CHECK(ReadFile((dir / "listing").string()) == "poses.csv\n");   // and nothing else: no temporary
}

TEST_CASE("outputs: a file grown past its size limit (ulimit -f) stops the run cleanly, not by SIGXFSZ") {
  const fs::path dir = ScratchDir("fsize");
  WriteText(dir / "run.xml", Runs("<text file=\"poses.csv\"/>", "wc", "200"));
  WriteText(dir / "poses.csv", "earlier\n");
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --quiet",
                                 "sh -c 'ulimit -f 64; exec \"$0\" \"$@\"'");
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("cannot write to " + (dir / "poses.csv").string() + ": File too large"));
  CHECK(ReadFile((dir / "poses.csv").string()) == "earlier\n");
  CHECK(Temporaries(dir).empty());
}

TEST_CASE("outputs: a special file (/dev/full) is written in place; its write errors stop the run") {
  const fs::path dir = ScratchDir("dev_full");
  // A few rows: the failure shows at the last flush, when the run ends. The run failed: its
  // other output is kept as .partial, not as the result.
  WriteText(dir / "run.xml", Runs("<text file=\"/dev/full\" states_file=\"states.csv\"/>"));
  WriteText(dir / "states.csv", "earlier\n");
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() +
                                 " --quiet --allow-output-anywhere --ticks 3");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("cannot write to /dev/full: No space left on device"));
  CHECK_THAT(r.err, ContainsSubstring("the failed run's outputs so far (earlier ones are left as they were):\n  " +
                                      (dir / "states.csv.partial").string()));
  CHECK(ReadFile((dir / "states.csv").string()) == "earlier\n");
}

TEST_CASE("outputs: an absurd run length is refused at load, from the file or the command line") {
  const fs::path dir = ScratchDir("length");
  WriteText(dir / "run.xml", Runs("", "wc", "1e12"));
  CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string());
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("run.xml:3: <experiment> attribute 'length': expected at most 10000000000 ticks"));
  WriteText(dir / "run.xml", Runs(""));
  r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --ticks 18000000000000000000");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("--ticks 18000000000000000000: expected at most 10000000000 ticks"));
}

TEST_CASE("outputs: a 100 MB attribute value is cut in the message, not echoed") {
  const fs::path dir = ScratchDir("huge_value");
  std::string xml = Runs("");
  const std::string value(100'000'000, '7');
  xml.replace(xml.find("left=\"5\""), 8, "left=\"" + value + "x\"");
  WriteText(dir / "run.xml", xml);
  xml.clear();
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string());
  CHECK(r.status == 1);
  CHECK(r.err.size() < 2000);
  CHECK_THAT(r.err, ContainsSubstring("run.xml:6: <params> attribute 'left': expected a finite number, found \"777"));
  CHECK_THAT(r.err, ContainsSubstring("... (100000001 characters)\""));
}

TEST_CASE("outputs: an element with 100,000 attributes is refused in linear time, not parsed in quadratic") {
  // TinyXML2 compares each attribute of an element with those before it: 100,000 attributes
  // took 40 s to parse. The count is checked first, by a linear scan of the text.
  auto load = [](int n, double* seconds) {
    std::string attributes;
    for (int i = 0; i < n; ++i) attributes += " a" + std::to_string(i) + "=\"1\"";
    std::string xml = Runs("");
    xml.replace(xml.find("<foot-bot id=\"fb0\""), 0,
                "<box id=\"b\" size=\"0.1,0.1,0.1\"" + attributes + "><body position=\"1.5,1.5,0\"/></box>\n    ");
    const auto start = std::chrono::steady_clock::now();
    const std::string message = LoadError(xml);
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return message;
  };
  double seconds = 0;
  CHECK_THAT(load(100'000, &seconds), ContainsSubstring("test.xml:11: <box>: the element has 100002 attributes; at most 1000 are read"));
  CHECK(seconds < 5);
  CHECK_THAT(load(1'000'000, &seconds), ContainsSubstring("the element has 1000002 attributes"));
  CHECK(seconds < 10);
  // Up to the limit, the attributes are read (and the first unknown one named).
  CHECK_THAT(load(998, &seconds), ContainsSubstring("test.xml:11: <box> attribute 'a0': unknown attribute"));
}

TEST_CASE("outputs: an allocation that fails during a tick is an error naming the tick, the robot and the phase") {
  const fs::path dir = ScratchDir("bad_alloc");
  std::string xml = Runs("", "tc");
  xml.replace(xml.find("throw_at=\"5\""), 12, "throw_at=\"5\" what=\"bad_alloc\"");
  WriteText(dir / "run.xml", xml);
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string());
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("tick 5, robot fb3 (controller 'tc'), control step: out of memory (std::bad_alloc)"));
}
