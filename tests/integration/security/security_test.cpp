// An experiment file is exchanged between people: what one may do to the machine it runs on
// (docs/reliability.md, the threat model). Apart from library= (code, by design), it may not
// delete a file, listen beyond loopback, write outside the run's output folder, or inject lines
// into an output; and the libraries it names are searched where the installed ones are first,
// and refused when any user could have replaced them.
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>

#include "common/hil/channel.h"
#include "common/utility/csv.h"
#include "integration/reliability/reliability_support.h"
#include "simulator/experiment_loader.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::reliability;

namespace {

const std::string kSource = SWARMANOID_SOURCE_DIR;

// Two foot-bots driving at fixed speeds; `vis` goes inside <visualization>, `extra` after
// <controllers>, `hil` on fb0's <controller>.
std::string TwoRobots(const std::string& vis, const std::string& extra = "", const std::string& hil = "") {
  return R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework><experiment length="1" ticks_per_second="10" random_seed="2"/></framework>
  <controllers>
    <test_wheels_controller id="wc" library="libtest_controllers">
      <actuators><differential_steering/><leds/></actuators><params left="5" right="4"/>
    </test_wheels_controller>
  </controllers>
)" + extra + R"(
  <arena size="4,4,1" center="0,0,0.5">
    <foot-bot id="fb0"><body position="-1,0,0"/><controller config="wc")" + hil + R"(/></foot-bot>
    <foot-bot id="fb1"><body position="1,0,0"/><controller config="wc"/></foot-bot>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization>)" + vis + R"(</visualization>
</swarmanoid-configuration>
)";
}

bool OsmesaInstalled() {
  sim::Simulation probe;
  probe.Loader().LoadCorePlugins();
  return probe.Registry().Find("visualization", "osmesa") != nullptr;
}

}  // namespace

// --- Deleting files ---------------------------------------------------------------------------

TEST_CASE("security: a HIL socket path naming an existing file is refused, and the file is kept") {
  const fs::path dir = ScratchDir("hil_victim");
  const fs::path victim = dir / "victim.tex";
  WriteText(victim, "a thesis chapter\n");
  WriteText(dir / "run.xml", TwoRobots("", "", " hil=\"unix:" + victim.string() + "\""));
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --hil-timeout 2");
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("run.xml:11: <controller> attribute 'hil': robot fb0 over HIL: cannot listen on unix:" +
                                      victim.string() + ": the path exists (and is not a socket)"));
  REQUIRE(fs::exists(victim));
  CHECK(ReadFile(victim.string()) == "a thesis chapter\n");
}

TEST_CASE("security: the HIL listener removes only the socket it bound, never another file") {
  const fs::path dir = ScratchDir("hil_socket");
  const std::string path = (dir / "fb0.sock").string();
  // A socket left by an earlier run is not removed to make room either.
  {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    ::close(fd);
  }
  try {
    hil::Listener listener(hil::Endpoint::Parse("unix:" + path));
    FAIL("listening on an existing socket path should fail");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), ContainsSubstring("the path exists (a socket"));
  }
  CHECK(fs::exists(path));
  fs::remove(path);
  {
    hil::Listener listener(hil::Endpoint::Parse("unix:" + path));
    CHECK(fs::is_socket(path));
  }
  CHECK_FALSE(fs::exists(path));  // its own socket, removed
  // A file put in the socket's place while it listened is left alone.
  {
    hil::Listener listener(hil::Endpoint::Parse("unix:" + path));
    fs::remove(path);
    WriteText(path, "not a socket");
  }
  CHECK(ReadFile(path) == "not a socket");
}

// --- Listening on the network -----------------------------------------------------------------

TEST_CASE("security: an experiment file may listen on loopback only; --hil elsewhere warns") {
  const fs::path dir = ScratchDir("hil_network");
  for (const std::string address : {"0.0.0.0:0", "10.1.2.3:5000", "192.168.0.1:0"}) {
    INFO(address);
    WriteText(dir / "run.xml", TwoRobots("", "", " hil=\"" + address + "\""));
    const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string());
    CHECK(r.status == 1);
    CHECK_THAT(r.err, ContainsSubstring("run.xml:11: <controller> attribute 'hil': robot fb0: an experiment file may "
                                        "listen on loopback only"));
    CHECK_THAT(r.err, ContainsSubstring("--hil fb0@" + address));
  }
  // The command line may, with a warning (the robot never connects: the run fails after 1 s).
  WriteText(dir / "plain.xml", TwoRobots(""));
  const CliResult r = Swarmanoid("run " + (dir / "plain.xml").string() + " --out " + dir.string() +
                                 " --hil fb0@0.0.0.0:0 --hil-timeout 1");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, ContainsSubstring("warning: hil: robot fb0 listens on 0.0.0.0:0, reachable from other machines"));
}

// --- Writing anywhere ---------------------------------------------------------------------------

TEST_CASE("security: outputs named in the file stay in the output folder, unless the command line allows more") {
  const fs::path dir = ScratchDir("confined");
  const fs::path out = dir / "out";
  const fs::path elsewhere = dir / "elsewhere";
  fs::create_directories(out);
  fs::create_directories(elsewhere);
  fs::create_symlink(elsewhere, out / "link");
  struct Case {
    std::string vis, attribute, why;
  };
  std::vector<Case> cases = {
      {"<text file=\"" + (elsewhere / "p.csv").string() + "\"/>", "file", "it is an absolute path elsewhere"},
      {"<text file=\"../elsewhere/p.csv\"/>", "file", "it climbs out with \"..\""},
      {"<text file=\"link/p.csv\"/>", "file", "it goes through a symbolic link to " + (elsewhere / "p.csv").string()},
      {"<text file=\"p.csv\" states_file=\"../s.csv\"/>", "states_file", "it climbs out"},
  };
  if (OsmesaInstalled()) {
    cases.push_back({"<osmesa width=\"32\" height=\"32\" period=\"5\" directory=\"../frames\"/>", "directory", "it climbs out"});
    cases.push_back({"<osmesa width=\"32\" height=\"32\" period=\"5\" video=\"" + (elsewhere / "x.mp4").string() + "\"/>", "video", "absolute path"});
    cases.push_back({"<osmesa width=\"32\" height=\"32\" period=\"0\" snapshot=\"../x.png\"/>", "snapshot", "it climbs out"});
  }
  for (const Case& c : cases) {
    INFO(c.vis);
    WriteText(dir / "run.xml", TwoRobots(c.vis));
    const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + out.string());
    CHECK(r.status == 1);
    CHECK_THAT(r.err, ContainsSubstring("run.xml:15: <"));
    CHECK_THAT(r.err, ContainsSubstring("attribute '" + c.attribute + "': the output "));
    CHECK_THAT(r.err, ContainsSubstring("leaves the output folder " + out.string()));
    CHECK_THAT(r.err, ContainsSubstring(c.why));
    CHECK_THAT(r.err, ContainsSubstring("--allow-output-anywhere"));
  }
  CHECK(fs::is_empty(elsewhere));
  CHECK_FALSE(fs::exists(dir / "s.csv"));
  CHECK_FALSE(fs::exists(dir / "frames"));

  // Loop functions' outputs too (the phat-bot's states_file).
  const std::string phatbot = ReadFile(kSource + "/experiments/phatbot_push.xml");
  REQUIRE(phatbot.find("states_file=\"phatbot_push_states.csv\"") != std::string::npos);
  std::string escaping = phatbot;
  escaping.replace(escaping.find("states_file=\"phatbot_push_states.csv\""), 37, "states_file=\"../phatbot.csv\"");
  WriteText(dir / "phatbot.xml", escaping);
  const CliResult lf = Swarmanoid("run " + (dir / "phatbot.xml").string() + " --out " + out.string() + " --ticks 2");
  CHECK(lf.status == 1);
  CHECK_THAT(lf.err, ContainsSubstring("<loop_functions> attribute 'states_file': the output \"../phatbot.csv\" leaves"));

  // With --allow-output-anywhere the paths are taken as written.
  WriteText(dir / "run.xml", TwoRobots("<text file=\"../elsewhere/p.csv\"/>"));
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + out.string() + " --allow-output-anywhere");
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(fs::exists(elsewhere / "p.csv"));
}

TEST_CASE("security: relative outputs land in the output folder, output/NAME/ by default") {
  const fs::path dir = ScratchDir("default_folder");
  WriteText(dir / "trip.xml", TwoRobots("<text file=\"sub/poses.csv\" states_file=\"states.csv\"/>"));
  const CliResult here = Swarmanoid("run " + (dir / "trip.xml").string() + " --out " + (dir / "output" / "trip").string());
  INFO(here.err);
  REQUIRE(here.status == 0);
  const fs::path folder = dir / "output" / "trip";
  CHECK(fs::exists(folder / "sub" / "poses.csv"));
  CHECK(fs::exists(folder / "states.csv"));
  CHECK_THAT(here.out, ContainsSubstring("output folder   " + folder.string()));
  CHECK_THAT(here.out, ContainsSubstring("wrote           sub/poses.csv ("));
  CHECK_THAT(here.out, ContainsSubstring("wrote           states.csv ("));
  // Without --out: output/<name>/ under the working folder.
  const std::string command = "cd " + dir.string() + " && " + std::string(SWARMANOID_CLI) + " run trip.xml";
  std::string output;
  REQUIRE(std::system((command + " > " + (dir / "log").string() + " 2>&1").c_str()) == 0);
  CHECK_THAT(ReadFile((dir / "log").string()), ContainsSubstring("output folder   " + folder.string()));
}

// --- Injecting lines ----------------------------------------------------------------------------

TEST_CASE("security: FSM names and labels with newlines, commas, quotes and NULs stay in their CSV fields") {
  const fs::path dir = ScratchDir("inject");
  const std::string script = kSource + "/tests/integration/security/scripts/inject.lua";
  const std::string xml = R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework><experiment length="0.5" ticks_per_second="10" random_seed="2"/></framework>
  <controllers><lua_controller id="lc" script=")" + script + R"("><actuators><differential_steering/></actuators></lua_controller></controllers>
  <arena size="4,4,1" center="0,0,0.5"><foot-bot id="fb0"><body position="0,0,0"/><controller config="lc"/></foot-bot></arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization><text file="poses.csv" states_file="states.csv"/><text file="poses.jsonl" format="jsonl"/></visualization>
</swarmanoid-configuration>
)";
  WriteText(dir / "inject.xml", xml);
  const CliResult r = Swarmanoid("run " + (dir / "inject.xml").string() + " --out " + dir.string() + " --quiet");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string states = ReadFile((dir / "states.csv").string());
  std::size_t pos = 0;
  std::vector<std::string> fields;
  REQUIRE(ReadCsvRecord(states, pos, fields));
  CHECK(fields == std::vector<std::string>{"tick", "id", "machine", "from", "to", "label"});
  REQUIRE(ReadCsvRecord(states, pos, fields));
  const std::string evil = "x\nssh-ed25519 AAAAC3Nza attacker@host\n";
  REQUIRE(fields.size() == 6);
  CHECK(fields[0] == "2");
  CHECK(fields[1] == "fb0");
  CHECK(fields[2] == "m,\"" + evil);
  CHECK(fields[3] == "calm");
  CHECK(fields[4] == "a,b\"c" + evil);  // the NUL ends a Lua string passed to C++: "tail" is not part of it
  CHECK(fields[5] == "go\r\n,\"" + evil);
  // No other record: the change is one row, however many line breaks its fields hold.
  CHECK_FALSE(ReadCsvRecord(states, pos, fields));
  // Every poses row is a whole record of 8 fields.
  const std::string poses = ReadFile((dir / "poses.csv").string());
  pos = 0;
  int rows = 0;
  while (ReadCsvRecord(poses, pos, fields)) {
    CHECK(fields.size() == 8);
    ++rows;
  }
  CHECK(rows == 1 + 6);
  // JSON lines: one object per line.
  std::istringstream jsonl(ReadFile((dir / "poses.jsonl").string()));
  int lines = 0;
  for (std::string line; std::getline(jsonl, line); ++lines) {
    CHECK(line.front() == '{');
    CHECK(line.back() == '}');
  }
  CHECK(lines == 6);
}

TEST_CASE("security: a run's error message with newlines, quotes and NULs stays one field of the batch summary") {
  const fs::path dir = ScratchDir("inject_summary");
  const std::string script = kSource + "/tests/integration/security/scripts/inject.lua";
  const std::string xml = R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework><experiment length="0.5" ticks_per_second="10" random_seed="2"/></framework>
  <controllers><lua_controller id="lc" script=")" + script + R"("><actuators><differential_steering/></actuators><params fail="yes"/></lua_controller></controllers>
  <arena size="4,4,1" center="0,0,0.5"><foot-bot id="fb0"><body position="0,0,0"/><controller config="lc"/></foot-bot></arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
</swarmanoid-configuration>
)";
  WriteText(dir / "fail.xml", xml);
  const CliResult r = Swarmanoid("batch " + (dir / "fail.xml").string() + " --runs 2 --jobs 2 --out " + (dir / "b").string());
  CHECK(r.status == 1);
  const std::string summary = ReadFile((dir / "b" / "summary.csv").string());
  std::size_t pos = 0;
  std::vector<std::string> fields;
  REQUIRE(ReadCsvRecord(summary, pos, fields));
  const std::size_t columns = fields.size();
  CHECK(fields.back() == "error");
  for (int k = 0; k < 2; ++k) {
    REQUIRE(ReadCsvRecord(summary, pos, fields));
    REQUIRE(fields.size() == columns);
    CHECK(fields[2] == "failed");
    CHECK_THAT(fields.back(), ContainsSubstring("a \"quoted\", line\nssh-ed25519 AAAAC3Nza attacker@host\n"));
  }
  CHECK_FALSE(ReadCsvRecord(summary, pos, fields));
}

// --- Code at load ------------------------------------------------------------------------------

TEST_CASE("security: installed plugin folders are searched before the experiment file's folder") {
  const fs::path dir = ScratchDir("search_order");
  // A library beside the file with the name of an installed one: not a plugin at all.
  fs::copy_file(fs::path(SWARMANOID_TEST_PLUGIN_DIR) / "libnot_a_plugin.so", dir / "libtest_controllers.so");
  WriteText(dir / "run.xml", TwoRobots("<text file=\"p.csv\"/>"));
  const CliResult r = Swarmanoid("run " + (dir / "run.xml").string() + " --out " + dir.string() + " --quiet");
  INFO(r.err);
  CHECK(r.status == 0);  // the installed libtest_controllers.so was loaded
}

TEST_CASE("security: a library that every user may write, or that sits in such a folder, is refused") {
  const fs::path dir = ScratchDir("world_writable");
  const fs::path plugins = dir / "plugins";
  fs::create_directories(plugins);
  fs::copy_file(fs::path(SWARMANOID_TEST_PLUGIN_DIR) / "libtest_controllers.so", plugins / "libmy_controllers.so");
  std::string xml = TwoRobots("<text file=\"p.csv\"/>");
  const std::string installed = "library=\"libtest_controllers\"";
  xml.replace(xml.find(installed), installed.size(), "library=\"plugins/libmy_controllers.so\"");
  WriteText(dir / "run.xml", xml);
  const std::string run = "run " + (dir / "run.xml").string() + " --out " + dir.string() + " --quiet";
  {
    const CliResult ok = Swarmanoid(run);
    INFO(ok.err);
    CHECK(ok.status == 0);  // the control case
  }
  ::chmod((plugins / "libmy_controllers.so").c_str(), 0646);
  {
    const CliResult r = Swarmanoid(run);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, ContainsSubstring("attribute 'library': refusing to load the library " +
                                        (plugins / "libmy_controllers.so").string() + ": the file is writable by every user"));
  }
  ::chmod((plugins / "libmy_controllers.so").c_str(), 0644);
  ::chmod(plugins.c_str(), 0777);
  {
    const CliResult r = Swarmanoid(run);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, ContainsSubstring("its folder " + plugins.string() + " is writable by every user"));
  }
  ::chmod(plugins.c_str(), 0755);
}
