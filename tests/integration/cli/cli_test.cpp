// The swarmanoid command as a newcomer meets it: every subcommand's --help, the summary of a run,
// `swarmanoid new controller`.
#include <filesystem>
#include <string>

#include "integration/harness.h"

namespace fs = std::filesystem;
using namespace swarmanoid::testing;

namespace {

// A fresh folder of its own under the system's temporary folder, removed at the end.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string t = (fs::temp_directory_path() / "swarmanoid_cli_test_XXXXXX").string();
    REQUIRE(mkdtemp(t.data()) != nullptr);
    path = t;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST_CASE("every subcommand has a --help that exits 0 and names its options", "[cli]") {
  const std::pair<std::string, std::vector<std::string>> commands[] = {
      {"run", {"usage: swarmanoid run FILE", "--out DIR", "--ticks N", "--seed N", "--result FILE", "--set"}},
      {"batch", {"usage: swarmanoid batch FILE", "--runs", "--jobs J", "--seed-base", "--slurm", "--summarize"}},
      {"render", {"usage: swarmanoid render FILE", "--tick N", "--camera ID", "--overlays"}},
      {"query", {"usage: swarmanoid query", "--markdown"}},
      {"new", {"usage: swarmanoid new controller NAME", "--root DIR", "--force"}},
  };
  for (const auto& [command, expected] : commands) {
    for (const std::string& form : {command + " --help", command + " -h", "help " + command,
                                    command + " experiments/diffusion.xml --help"}) {
      std::string out;
      INFO("swarmanoid " << form);
      CHECK(RunCli(form, &out) == 0);
      for (const auto& e : expected) CHECK_THAT(out, ContainsSubstring(e));
      // One command's help, not the whole text.
      if (command != "batch") CHECK_THAT(out, !ContainsSubstring("--runs N"));
    }
  }
  std::string out;
  CHECK(RunCli("--help", &out) == 0);
  for (const char* c : {"run FILE", "render FILE", "batch FILE", "query [KIND|NAME]", "new controller NAME"})
    CHECK_THAT(out, ContainsSubstring(c));
  CHECK(RunCli("help nosuch", &out) == 2);
  CHECK_THAT(out, ContainsSubstring("unknown command 'nosuch'"));
  CHECK(RunCli("run --no-such-option x.xml", &out) == 2);
  CHECK(RunCli("query --no-such-option", &out) == 2);
  CHECK_THAT(out, ContainsSubstring("query: unknown option --no-such-option"));
}

TEST_CASE("the summary of a run lists every file written and the loop functions' results", "[cli]") {
  ScratchDir dir;
  std::string out;
  REQUIRE(RunCli(std::string("run ") + SWARMANOID_SOURCE_DIR + "/experiments/assembly.xml --out " + dir.path.string(),
                 &out) == 0);
  INFO(out);
  CHECK_THAT(out, ContainsSubstring("output folder   " + dir.path.string()));
  CHECK_THAT(out, !ContainsSubstring("output          none"));
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.path)) {
    if (!e.is_regular_file()) continue;
    ++files;
    CHECK_THAT(out, ContainsSubstring("wrote           " + fs::relative(e.path(), dir.path).string()));
  }
  CHECK(files >= 1);
  // The phat-bot loop functions' results, as --result writes them.
  CHECK_THAT(out, ContainsSubstring("results         (loop functions)"));
  CHECK_THAT(out, ContainsSubstring("    assembled "));
  CHECK_THAT(out, ContainsSubstring("    ticks_to_assemble "));
}

TEST_CASE("swarmanoid new controller writes a controller, its CMake file and an experiment", "[cli]") {
  ScratchDir dir;
  std::string out;
  CHECK(RunCli("new controller my_bot --root " + dir.path.string(), &out) == 1);
  CHECK_THAT(out, ContainsSubstring("is not a folder: run it from the swarmanoid source tree, or give --root DIR"));
  fs::create_directories(dir.path / "user" / "controllers");
  REQUIRE(RunCli("new controller my_bot --root " + dir.path.string(), &out) == 0);
  INFO(out);
  const std::string source = ReadFile((dir.path / "user/controllers/my_bot/my_bot.cpp").string());
  CHECK_THAT(source, ContainsSubstring("class MyBot : public CCI_Controller"));
  CHECK_THAT(source, ContainsSubstring(".name = \"my_bot\""));
  CHECK_THAT(ReadFile((dir.path / "user/controllers/my_bot/CMakeLists.txt").string()),
             ContainsSubstring("swarmanoid_add_controller(my_bot my_bot.cpp)"));
  CHECK_THAT(ReadFile((dir.path / "experiments/my_bot.xml").string()),
             ContainsSubstring("<my_bot id=\"ctrl\" library=\"libmy_bot\">"));
  CHECK_THAT(out, ContainsSubstring("next: scripts/build --sim && build/bin/swarmanoid run experiments/my_bot.xml"));
  // Nothing is overwritten without --force.
  CHECK(RunCli("new controller my_bot --root " + dir.path.string(), &out) == 1);
  CHECK_THAT(out, ContainsSubstring("my_bot.cpp exists already (--force overwrites it)"));
  CHECK(RunCli("new controller my_bot --force --root " + dir.path.string(), &out) == 0);
  CHECK(RunCli("new controller My-Bot --root " + dir.path.string(), &out) == 2);
  CHECK_THAT(out, ContainsSubstring("NAME must be lower case letters"));
  CHECK(RunCli("new robot x --root " + dir.path.string(), &out) == 2);
  CHECK_THAT(out, ContainsSubstring("expected `new controller NAME`, found 'robot'"));
}
