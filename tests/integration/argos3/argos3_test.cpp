// The ARGoS3 compatibility layer on the small ARGoS3 project of tests/argos3 (a controller and
// loop functions written against ARGoS3's API only, its own CMakeLists.txt, an .argos file in
// ARGoS3's format): the experiment runs unchanged, its loop functions' file lands in the
// output folder, ARGoS3-only elements get a notice or an error naming file and line.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "integration/harness.h"
#include "simulator/compat_xml.h"
#include "simulator/entity.h"

#ifdef SWARMANOID_ARGOS3_PROJECT_DIR

namespace swarmanoid::testing {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::ContainsSubstring;

const std::string kProject = SWARMANOID_ARGOS3_PROJECT_DIR;  // where its build/ is
const std::string kWalk = std::string(SWARMANOID_SOURCE_DIR) + "/tests/argos3/experiments/walk.argos";

// A fresh folder of this test's own.
struct TempFolder {
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "swarmanoid_argos3_XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string path;
};

// Loads an ARGoS3 document as `swarmanoid run` does: translated, library paths against the
// project's folder (ARGoS3's working folder).
std::unique_ptr<sim::Simulation> LoadArgos3(ConfigDocument& doc, const std::string& out, sim::Argos3Translation* t = nullptr) {
  sim::Argos3Translation translation = sim::TranslateArgos3(doc, kProject);
  if (t) *t = translation;
  sim::RunOptions options;
  options.output_dir = out;
  auto simulation = std::make_unique<sim::Simulation>();
  simulation->Load(doc, options);
  return simulation;
}

std::string RunWalk(std::uint64_t seed, const std::string& out) {
  ConfigDocument doc = ConfigDocument::LoadFile(kWalk);
  doc.ApplyOverride("framework/experiment@random_seed=" + std::to_string(seed));
  auto simulation = LoadArgos3(doc, out);
  while (!simulation->IsFinished()) simulation->Step();
  simulation->Finish();
  return ReadFile(out + "/walk.txt");
}

std::string TranslationError(const std::string& xml) {
  ConfigDocument doc = ConfigDocument::Parse(xml, "test.argos");
  try {
    sim::TranslateArgos3(doc, kProject);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected the translation to fail");
  return "";
}

// An ARGoS3 file around `arena` and `engines`, with the test project's walker.
std::string Argos3File(const std::string& arena, const std::string& devices = "",
                       const std::string& engines = "<dynamics2d id=\"d\" />", const std::string& media = "") {
  return "<?xml version=\"1.0\" ?>\n<argos-configuration>\n"
         "<framework><experiment length=\"1\" ticks_per_second=\"10\" random_seed=\"1\" /></framework>\n"
         "<controllers>\n<test_walker_controller id=\"w\" library=\"build/controllers/test_walker/libtest_walker\">\n"
         "<actuators><differential_steering implementation=\"default\" /></actuators>\n"
         "<sensors>" + devices + "</sensors>\n<params threshold=\"0.1\" />\n</test_walker_controller>\n</controllers>\n"
         "<arena size=\"2,2,1\" center=\"0,0,0.5\">\n" + arena + "\n</arena>\n"
         "<physics_engines>" + engines + "</physics_engines>\n<media>" + media + "</media>\n</argos-configuration>\n";
}

TEST_CASE("ARGoS3 layer: an ARGoS3 project's experiment runs unchanged until its loop functions end it") {
  TempFolder out;
  ConfigDocument doc = ConfigDocument::LoadFile(kWalk);
  sim::Argos3Translation translation;
  auto simulation = LoadArgos3(doc, out.path, &translation);
  REQUIRE(translation.translated);
  // GUI-only settings are dropped, each with the line it is on.
  std::string notices;
  for (const auto& n : translation.notices) notices += n + "\n";
  CHECK_THAT(notices, ContainsSubstring("walk.argos:18: <footbot_proximity> attribute 'show_rays'"));
  CHECK_THAT(notices, ContainsSubstring("walk.argos:64: <qt-opengl>: ARGoS3's GUI is not built here"));
  CHECK_THAT(notices, ContainsSubstring("<dynamics2d>: ARGoS3's 2D dynamics engine runs on swarmanoid's kinematics2d"));

  const auto& robots = simulation->GetSpace().Robots();
  REQUIRE(robots.size() == 6);
  std::vector<math::Vector3> start;
  for (const auto* r : robots) start.push_back(r->body.position);
  // length="0": the loop functions' IsExperimentFinished ends the run, at their steps="200".
  CHECK(simulation->MaxTicks() == 0);
  while (!simulation->IsFinished()) simulation->Step();
  CHECK(simulation->Tick() == 200);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    INFO(robots[i]->Id());
    CHECK((robots[i]->body.position - start[i]).norm() > 0.05);
    // The walls hold them in.
    CHECK(std::abs(robots[i]->body.position.x()) < 0.95);
    CHECK(std::abs(robots[i]->body.position.y()) < 0.95);
  }
  simulation->Finish();

  // The loop functions' own file (output="walk.txt") is in the run's output folder, not in the
  // working folder; one line per step after the header, the walkers turned at the walls, and
  // the ground sensors saw the loop functions' black half.
  CHECK_FALSE(fs::exists("walk.txt"));
  std::istringstream lines(ReadFile(out.path + "/walk.txt"));
  std::string line, last;
  int count = 0;
  bool some_on_black = false;
  std::getline(lines, line);
  CHECK(line == "# tick\ton_black\tturns");
  while (std::getline(lines, line)) {
    ++count;
    last = line;
    std::istringstream fields(line);
    int tick = 0, on_black = 0, turns = 0;
    fields >> tick >> on_black >> turns;
    CHECK(tick == count);
    CHECK(on_black <= 6);
    some_on_black = some_on_black || (on_black > 0 && on_black < 6);
  }
  CHECK(count == 200);
  CHECK(some_on_black);
  std::istringstream fields(last);
  int tick = 0, on_black = 0, turns = 0;
  fields >> tick >> on_black >> turns;
  CHECK(turns > 0);
}

TEST_CASE("ARGoS3 layer: the same seed gives the same run, another seed another") {
  TempFolder a, b, c;
  const std::string first = RunWalk(11, a.path);
  CHECK(first == RunWalk(11, b.path));
  CHECK(first != RunWalk(12, c.path));
}

TEST_CASE("ARGoS3 layer: an ARGoS3 controller's exception names it and its message") {
  TempFolder out;
  ConfigDocument doc = ConfigDocument::LoadFile(kWalk);
  doc.ApplyOverride("controllers/test_walker_controller/params@threshold=0");
  try {
    LoadArgos3(doc, out.path);
    FAIL("expected the load to fail");
  } catch (const std::exception& e) {
    CHECK_THAT(e.what(), ContainsSubstring("threshold must be positive, found 0"));
  }
}

TEST_CASE("ARGoS3 layer: ARGoS3-only elements are errors naming file, line and what to use") {
  CHECK_THAT(TranslationError(Argos3File("\n<pi-puck id=\"p\"><body position=\"0,0,0\" orientation=\"0,0,0\" />"
                                         "<controller config=\"w\" /></pi-puck>")),
             ContainsSubstring("test.argos:13: <pi-puck>: ARGoS3's <pi-puck>: swarmanoid has no pi-puck robot: use foot-bot"));
  CHECK_THAT(TranslationError(Argos3File("", "<eyebot_proximity implementation=\"default\" />")),
             ContainsSubstring("test.argos:7: <eyebot_proximity>: ARGoS3's sensor <eyebot_proximity> has no counterpart "
                               "here: the eye-bot has no proximity sensor here: use eyebot_distance_scanner"));
  CHECK_THAT(TranslationError(Argos3File("", "", "<dynamics2d id=\"d\" />", "\n<tag id=\"t\" />")),
             ContainsSubstring("test.argos:16: <tag>: ARGoS3's <tag> medium has no counterpart here"));
  CHECK_THAT(TranslationError(Argos3File("<foot-bot id=\"f\" rab_data_size=\"20\"><body position=\"0,0,0\" "
                                         "orientation=\"0,0,0\" /><controller config=\"w\" /></foot-bot>")),
             ContainsSubstring("test.argos:12: <foot-bot> attribute 'rab_data_size': swarmanoid's range-and-bearing "
                               "payload holds at most 10 bytes"));
  CHECK_THAT(TranslationError(Argos3File("", "",
                                         "<dynamics2d id=\"d\">\n<boundaries><top height=\"1\" /><botton height=\"0\" />"
                                         "\n<sides><vertex point=\"0,0\" /><vertex point=\"1,0\" />"
                                         "<vertex point=\"0,1\" /></sides></boundaries></dynamics2d>")),
             ContainsSubstring("test.argos:16: <sides>: only rectangular ARGoS3 boundaries"));
}

TEST_CASE("ARGoS3 layer: ARGoS3's own settings get a notice with their line, and the run loads") {
  TempFolder out;
  const std::string xml =
      "<?xml version=\"1.0\" ?>\n<argos-configuration>\n"
      "<framework><system threads=\"0\" method=\"balance_quantity\" />\n"
      "<experiment length=\"1\" ticks_per_second=\"10\" real_time=\"true\" /></framework>\n"
      "<profiling file=\"profile.txt\" format=\"human_readable\" />\n"
      "<controllers>\n<test_walker_controller id=\"w\" library=\"build/controllers/test_walker/libtest_walker\">\n"
      "<actuators><differential_steering implementation=\"default\" /><leds implementation=\"default\" /></actuators>\n"
      "<sensors><footbot_proximity implementation=\"default\" /><footbot_motor_ground implementation=\"default\" /></sensors>\n<params threshold=\"0.1\" />\n"
      "</test_walker_controller>\n</controllers>\n"
      "<arena size=\"2,2,1\" center=\"0,0,0.5\" positional_grid_size=\"2,2,1\">\n"
      "<floor id=\"floor\" source=\"loop_functions\" pixels_per_meter=\"10\" /><foot-bot id=\"f\" rab_range=\"2\"><body position=\"0,0,0\" orientation=\"0,0,0\" /><controller config=\"w\" /></foot-bot>\n"
      "</arena>\n<physics_engines><dynamics2d id=\"d\" iterations=\"10\" /></physics_engines>\n"
      "<media><led id=\"leds\" index=\"grid\" grid_size=\"1,1,1\" /></media>\n</argos-configuration>\n";
  ConfigDocument doc = ConfigDocument::Parse(xml, "settings.argos");
  sim::Argos3Translation translation;
  auto simulation = LoadArgos3(doc, out.path, &translation);
  std::string notices;
  for (const auto& n : translation.notices) notices += n + "\n";
  INFO(notices);
  CHECK_THAT(notices, ContainsSubstring("settings.argos:3: <system> attribute 'method': ARGoS3's thread scheduling"));
  CHECK_THAT(notices, ContainsSubstring("settings.argos:4: <experiment> attribute 'real_time': ARGoS3 GUI pacing"));
  CHECK_THAT(notices, ContainsSubstring("settings.argos:4: <experiment> attribute 'random_seed': ARGoS3 draws a seed "
                                        "from the clock"));
  CHECK_THAT(notices, ContainsSubstring("settings.argos:5: <profiling>: ARGoS3's profiler is not here"));
  CHECK_THAT(notices, ContainsSubstring("settings.argos:13: <arena> attribute 'positional_grid_size'"));
  CHECK_THAT(notices, ContainsSubstring("settings.argos:16: <dynamics2d> attribute 'iterations'"));
  CHECK_THAT(notices, ContainsSubstring("settings.argos:17: <led> attribute 'index'"));
  // length="1" at 10 ticks per second.
  for (int i = 0; i < 10; ++i) simulation->Step();
  CHECK(simulation->IsFinished());
}

TEST_CASE("ARGoS3 layer: argos3 -c FILE runs an ARGoS3 experiment from the project's folder") {
  TempFolder out;
  const std::string command = "cd '" + kProject + "' && " + SWARMANOID_CLI + " argos3 -c '" + kWalk + "' -z --out '" +
                              out.path + "' > '" + out.path + "/log' 2>&1";
  const int status = std::system(command.c_str());
  const std::string log = ReadFile(out.path + "/log");
  INFO(log);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK_THAT(log, ContainsSubstring("ARGoS3: " + kWalk + ":64: <qt-opengl>"));
  CHECK_THAT(log, ContainsSubstring("ticks           200"));
  CHECK(fs::exists(out.path + "/walk.txt"));
  CHECK_FALSE(fs::exists(kProject + "/walk.txt"));

  // Without -c: ARGoS3's usage error.
  std::string output;
  CHECK(RunCli("argos3 -z", &output) != 0);
  CHECK_THAT(output, ContainsSubstring("argos3 needs -c FILE"));
}

// An ARGoS3 file whose foot-bots run a Lua script of ARGoS3's style.
std::string Argos3LuaFile(const std::string& script, const std::string& length = "100") {
  return "<?xml version=\"1.0\" ?>\n<argos-configuration>\n"
         "<framework><experiment length=\"" + length + "\" ticks_per_second=\"10\" random_seed=\"3\" /></framework>\n"
         "<controllers>\n<lua_controller id=\"lua\">\n"
         "<actuators><differential_steering implementation=\"default\" /><leds implementation=\"default\" medium=\"leds\" />"
         "<range_and_bearing implementation=\"default\" /></actuators>\n"
         "<sensors><footbot_proximity implementation=\"default\" show_rays=\"true\" />"
         "<range_and_bearing implementation=\"medium\" medium=\"rab\" /></sensors>\n"
         "<params script=\"" + std::string(SWARMANOID_SOURCE_DIR) + "/tests/argos3/lua/" + script + "\" />\n"
         "</lua_controller>\n</controllers>\n"
         "<arena size=\"2,2,1\" center=\"0,0,0.5\">\n"
         "<box id=\"wall_east\" size=\"0.1,2,0.5\" movable=\"false\"><body position=\"0.9,0,0\" orientation=\"0,0,0\" /></box>\n"
         "<foot-bot id=\"fb0\"><body position=\"0,0,0\" orientation=\"0,0,0\" /><controller config=\"lua\" /></foot-bot>\n"
         "<foot-bot id=\"fb1\"><body position=\"-0.5,0.3,0\" orientation=\"0,0,0\" /><controller config=\"lua\" /></foot-bot>\n"
         "</arena>\n<physics_engines><dynamics2d id=\"d\" /></physics_engines>\n"
         "<media><range_and_bearing id=\"rab\" /><led id=\"leds\" /></media>\n</argos-configuration>\n";
}

TEST_CASE("ARGoS3 layer: a Lua controller written for ARGoS3 runs on ARGoS3's Lua API") {
  TempFolder out;
  ConfigDocument doc = ConfigDocument::Parse(Argos3LuaFile("diffusion.lua"), "lua.argos");
  std::vector<std::string> log;
  Log::SetSink([&](LogLevel, const std::string& line) { log.push_back(line); });
  std::unique_ptr<sim::Simulation> simulation;
  REQUIRE_NOTHROW(simulation = LoadArgos3(doc, out.path));
  const auto& robots = simulation->GetSpace().Robots();
  REQUIRE(robots.size() == 2);
  // The script's own assertions check robot.random's ARGoS3 ranges every tick.
  double farthest = robots[0]->body.position.x();
  bool red = false;
  while (!simulation->IsFinished()) {
    REQUIRE_NOTHROW(simulation->Step());
    farthest = std::max(farthest, robots[0]->body.position.x());
    red = red || robots[0]->leds->leds[0].color == Color{255, 0, 0};
  }
  // fb0 drove up to the wall and turned there, its LEDs red while turning.
  CHECK(farthest > 0.5);
  CHECK(farthest < 0.9 - 0.05 - 0.085 + 1e-6);
  CHECK(red);
  simulation->Finish();
  Log::SetSink({});
  std::string all;
  for (const auto& l : log) all += l + "\n";
  INFO(all);
  // ARGoS3's log: the arguments one after the other.
  CHECK_THAT(all, ContainsSubstring("init fb0\n"));
  // Each robot turned and heard the other's count over range and bearing.
  CHECK_THAT(all, ContainsSubstring("turns: "));
  CHECK_THAT(all, !ContainsSubstring("turns: 0 "));
  CHECK_THAT(all, !ContainsSubstring("heard: nothing"));
}

TEST_CASE("ARGoS3 layer: an ARGoS3 Lua name swarmanoid lacks stops the script at its line, naming what to use") {
  TempFolder out;
  ConfigDocument doc = ConfigDocument::Parse(Argos3LuaFile("camera.lua", "5"), "lua.argos");
  std::unique_ptr<sim::Simulation> simulation;
  REQUIRE_NOTHROW(simulation = LoadArgos3(doc, out.path));
  try {
    simulation->Run();
    FAIL("expected the script to stop");
  } catch (const InputError& e) {
    const std::string message = e.what();
    CHECK_THAT(message, ContainsSubstring("camera.lua:3"));
    CHECK_THAT(message, ContainsSubstring("ARGoS3's robot.colored_blob_omnidirectional_camera is not available here"));
    CHECK_THAT(message, ContainsSubstring("use robot.camera"));
  }
}

TEST_CASE("ARGoS3 layer: ARGoS3's foot-bot gripper grips a movable cylinder and drags it") {
  // A cylinder 5 mm in front of the jaws; the script locks the gripper and backs away.
  const std::string file =
      "<?xml version=\"1.0\" ?>\n<argos-configuration>\n"
      "<framework><experiment length=\"3\" ticks_per_second=\"10\" random_seed=\"1\" /></framework>\n"
      "<controllers>\n<lua_controller id=\"lua\">\n"
      "<actuators><differential_steering implementation=\"default\" /><footbot_gripper implementation=\"default\" />"
      "</actuators>\n<sensors />\n"
      "<params script=\"" + std::string(SWARMANOID_SOURCE_DIR) + "/tests/argos3/lua/grip.lua\" />\n"
      "</lua_controller>\n</controllers>\n"
      "<arena size=\"3,3,1\" center=\"0,0,0.5\">\n"
      "<foot-bot id=\"fb0\"><body position=\"0,0,0\" orientation=\"0,0,0\" /><controller config=\"lua\" /></foot-bot>\n"
      "<cylinder id=\"c\" radius=\"0.1\" height=\"0.2\" mass=\"0.1\" movable=\"true\"><body position=\"0.19,0,0\" "
      "orientation=\"0,0,0\" /></cylinder>\n"
      "</arena>\n<physics_engines><dynamics2d id=\"d\" /></physics_engines>\n<media />\n</argos-configuration>\n";
  TempFolder out;
  ConfigDocument doc = ConfigDocument::Parse(file, "grip.argos");
  std::unique_ptr<sim::Simulation> simulation;
  REQUIRE_NOTHROW(simulation = LoadArgos3(doc, out.path));
  sim::Entity* cylinder = nullptr;
  for (const auto& e : simulation->GetSpace().Entities())
    if (e->Id() == "c") cylinder = e.get();
  REQUIRE(cylinder);
  REQUIRE_NOTHROW(simulation->Run());
  // 3 s back at 5 cm/s: the cylinder comes along (without objects="true" it stays at 0.19 m).
  CHECK(cylinder->body.position.x() < 0.19 - 0.08);
  simulation->Finish();
}

// The test project's embedding/reset_twice on `file` with seeds 11 and 22, from a folder of its
// own (the loop functions write walk.txt in the working folder, as in ARGoS3) whose build/ is the
// project's: its output, once it exited 0 saying OK.
std::string ResetTwice(const std::string& file) {
  TempFolder work;
  fs::create_directory_symlink(kProject + "/build", work.path + "/build");
  const std::string command = "cd '" + work.path + "' && '" + SWARMANOID_ARGOS3_RESET_TWICE + "' '" + file +
                              "' 11 22 walk.txt > log 2>&1";
  const int status = std::system(command.c_str());
  const std::string log = ReadFile(work.path + "/log");
  INFO(log);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK_THAT(log, ContainsSubstring("OK"));
  return log;
}

TEST_CASE("ARGoS3 layer: an embedding program's Reset(seed) run equals a fresh run of that seed") {
  const std::string log = ResetTwice(kWalk);
  INFO(log);
  // Each run went to the loop functions' end (200 ticks) and wrote its file from the start.
  CHECK_THAT(log, ContainsSubstring("== seed 22 after Reset\nclock 200\n"));
  CHECK_THAT(log, ContainsSubstring("clock 200\nfb0 "));
  CHECK_THAT(log, ContainsSubstring("# tick\ton_black\tturns\n1\t"));
}

TEST_CASE("ARGoS3 layer: a controller's <params> naming a file of the working folder reads it from there") {
  TempFolder out;
  const std::string xml =
      "<?xml version=\"1.0\" ?>\n<argos-configuration>\n"
      "<framework><experiment length=\"1\" ticks_per_second=\"10\" random_seed=\"1\" /></framework>\n"
      "<controllers>\n<test_walker_controller id=\"w\" library=\"build/controllers/test_walker/libtest_walker\">\n"
      "<actuators><differential_steering implementation=\"default\" /><leds implementation=\"default\" /></actuators>\n"
      "<sensors><footbot_proximity implementation=\"default\" /><footbot_motor_ground implementation=\"default\" /></sensors>\n"
      "<params threshold=\"0.1\" output=\"mine.txt\" up=\"../argos3/build/controllers/test_walker/libtest_walker.so\"><table file=\"build/controllers/test_walker/libtest_walker.so\" /></params>\n"
      "</test_walker_controller>\n</controllers>\n"
      "<arena size=\"2,2,1\" center=\"0,0,0.5\"><floor id=\"floor\" source=\"loop_functions\" />\n"
      "<foot-bot id=\"f\"><body position=\"0,0,0\" orientation=\"0,0,0\" /><controller config=\"w\" /></foot-bot>\n"
      "</arena>\n<physics_engines><dynamics2d id=\"d\" /></physics_engines>\n</argos-configuration>\n";
  ConfigDocument doc = ConfigDocument::Parse(xml, "inputs.argos");
  sim::Argos3Translation translation;
  auto simulation = LoadArgos3(doc, out.path, &translation);
  std::string notices;
  for (const auto& n : translation.notices) notices += n + "\n";
  CHECK_THAT(notices, ContainsSubstring("inputs.argos:8: <table> attribute 'file': names a file of the working folder: read from /"));
  const ConfigNode params = doc.Root().RequiredChild("controllers").Children()[0].RequiredChild("params");
  const std::string file = params.RequiredChild("table").GetText("file");
  CHECK(fs::path(file).is_absolute());
  CHECK(fs::exists(file));
  // A name that is no file of the working folder stays as it is (an output, say).
  CHECK(params.GetText("output") == "mine.txt");
  CHECK(params.GetText("threshold") == "0.1");
  // A file reached by climbing out of the working folder is not given: it stays relative.
  CHECK(params.GetText("up") == "../argos3/build/controllers/test_walker/libtest_walker.so");
}

const std::string kPlace = std::string(SWARMANOID_SOURCE_DIR) + "/tests/argos3/experiments/place.argos";

// place.argos's end: every robot's pose, and its loop functions' file.
std::string RunPlace(const std::string& out, const std::string& override_a = "", const std::string& override_b = "") {
  ConfigDocument doc = ConfigDocument::LoadFile(kPlace);
  for (const std::string& o : {override_a, override_b})
    if (!o.empty()) doc.ApplyOverride(o);
  auto simulation = LoadArgos3(doc, out);
  simulation->Run();
  simulation->Finish();
  std::ostringstream poses;
  poses.precision(17);
  for (const auto* robot : simulation->GetSpace().Robots())
    poses << robot->Id() << " " << robot->body.position.x() << " " << robot->body.position.y() << "\n";
  return poses.str() + ReadFile(out + "/walk.txt");
}

TEST_CASE("ARGoS3 layer: loop functions add robots made with new (AddEntity), which run with their controllers") {
  TempFolder out;
  ConfigDocument doc = ConfigDocument::LoadFile(kPlace);
  auto simulation = LoadArgos3(doc, out.path);
  const sim::Space& space = simulation->GetSpace();
  REQUIRE(space.Robots().size() == 10);  // the file's two, then the eight added
  std::vector<math::Vector3> start;
  for (std::size_t i = 0; i < 10; ++i) {
    const sim::Entity& robot = *space.Robots()[i];
    CHECK(robot.Id() == (i < 2 ? "fb" + std::to_string(i) : "added" + std::to_string(i - 2)));
    CHECK(robot.controllable->host);
    // MoveEntity placed each inside the walls, clear of every other body.
    CHECK(std::abs(robot.body.position.x()) <= 0.8);
    CHECK(std::abs(robot.body.position.y()) <= 0.8);
    CHECK_FALSE(space.ShapeOverlaps(robot.body.shape, robot.body.position.head<2>(), robot.body.yaw,
                                    static_cast<std::uint32_t>(robot.Index()), nullptr));
    start.push_back(robot.body.position);
  }
  simulation->Run();
  CHECK(simulation->Tick() == 100);
  for (std::size_t i = 2; i < 10; ++i) CHECK((space.Robots()[i]->body.position - start[i]).norm() > 0.05);
  simulation->Finish();
  const std::string walk = ReadFile(out.path + "/walk.txt");
  CHECK(std::count(walk.begin(), walk.end(), '\n') == 101);
}

TEST_CASE("ARGoS3 layer: robots the loop functions add are placed and run the same for any thread count") {
  TempFolder a, b, c;
  const std::string one = RunPlace(a.path);
  CHECK(one == RunPlace(b.path, "framework/system@threads=2"));
  CHECK(one != RunPlace(c.path, "framework/experiment@random_seed=8"));
}

TEST_CASE("ARGoS3 layer: AddEntity during the run is an error naming the entity and where to add it") {
  TempFolder out;
  ConfigDocument doc = ConfigDocument::LoadFile(kPlace);
  doc.ApplyOverride("loop_functions/place@late=true");
  auto simulation = LoadArgos3(doc, out.path);
  CHECK_THROWS_WITH(simulation->Run(), ContainsSubstring("AddEntity(too_late)") &&
                                           ContainsSubstring("in the loop functions' Init here, before the first tick"));
}

TEST_CASE("ARGoS3 layer: an embedding program's Reset keeps the robots its loop functions added") {
  const std::string log = ResetTwice(kPlace);
  INFO(log);
  CHECK_THAT(log, ContainsSubstring("== seed 22 after Reset\nclock 100\nadded0 "));
}

}  // namespace
}  // namespace swarmanoid::testing

#endif
