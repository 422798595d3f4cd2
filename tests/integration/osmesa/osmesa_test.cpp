// The osmesa visualization end to end: real experiments rendered off-screen into small PNG
// frames, read back with libpng and checked pixel by pixel; its errors; the render command.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "integration/harness.h"
#include "simulator/experiment_loader.h"
#include "integration/osmesa/png_image.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
namespace fs = std::filesystem;

namespace {

constexpr Pixel kRed = {255, 0, 0};
constexpr Pixel kGreen = {0, 255, 0};
constexpr Pixel kFloor = {10, 200, 30};  // the floor colour the tests ask for

// A fresh folder for one test's frames (the tests run from the source tree: never write
// there), removed when the test program ends.
std::string TempDir(const std::string& name) {
  struct Cleanup {
    std::vector<fs::path> dirs;
    ~Cleanup() {
      std::error_code ec;
      for (const auto& d : dirs) fs::remove_all(d, ec);
    }
  };
  static Cleanup cleanup;
  const fs::path dir = fs::temp_directory_path() / ("swarmanoid_osmesa_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  cleanup.dirs.push_back(dir);
  return dir.string();
}

// The osmesa plugin is optional (built only where OSMesa is): skip when it is not installed.
void RequirePlugin() {
  sim::Simulation probe;
  probe.Loader().LoadCorePlugins();
  if (!probe.Registry().Find("visualization", "osmesa")) SKIP("the osmesa plugin is not built here");
}

// One foot-bot at `x, y`, lit `color`, driving at `speed` cm/s, in a 4 m arena with a plain
// floor of kFloor; `vis` is the <osmesa> element's inside and `attributes` its attributes.
std::string Scene(const std::string& attributes, const std::string& vis, const std::string& color = "red",
                  double speed = 0.0, const std::string& more_arena = "") {
  Experiment e;
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<actuators><differential_steering/><leds/></actuators><sensors><footbot_proximity/></sensors>
<params left=")" + std::to_string(speed) + "\" right=\"" + std::to_string(speed) + "\" color=\"" + color +
                  R"("/></test_wheels_controller></controllers>)";
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>)" +
            more_arena;
  e.extra = "<visualization><osmesa floor_color=\"10,200,30\" " + attributes + ">" + vis + "</osmesa></visualization>";
  return e.Text();
}

// A top-down camera at height `h` above (x, y), image y axis = world +y.
std::string TopCamera(double x, double y, double h, double fov = 40, const std::string& extra = "") {
  return "<camera position=\"" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(h) +
         "\" look_at=\"" + std::to_string(x) + "," + std::to_string(y) + ",0\" up=\"0,1,0\" fov=\"" +
         std::to_string(fov) + "\" " + extra + "/>";
}

// Where the top-down camera above (cx, cy) at height h draws the world point (x, y, z).
void Project(double cx, double cy, double h, double fov_deg, int width, int height, double x, double y, double z,
             double* px, double* py) {
  const double f = 0.5 * height / std::tan(0.5 * fov_deg * 3.14159265358979323846 / 180.0);
  *px = 0.5 * width + (x - cx) * f / (h - z);
  *py = 0.5 * height - (y - cy) * f / (h - z);
}

// Loads, runs `ticks` ticks, finishes (videos, snapshots).
std::unique_ptr<sim::Simulation> RunFor(const std::string& xml, std::uint64_t ticks) {
  auto s = Load(xml);
  for (std::uint64_t i = 0; i < ticks; ++i) s->Step();
  s->Finish();
  return s;
}

// The frame of `tick` in `dir`: a camera's folder, or the `directory` of a one-camera run, whose
// frames are in its one sub-folder (the camera's id, camera0, or overview).
std::string Frame(const std::string& dir, std::uint64_t tick) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%08llu.png", static_cast<unsigned long long>(tick));
  fs::path folder(dir);
  std::error_code ec;
  std::vector<fs::path> subfolders;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_directory()) subfolders.push_back(e.path());
  if (subfolders.size() == 1 && !fs::exists(folder / name)) folder = subfolders.front();
  return (folder / name).string();
}

std::string Describe(const sim::Simulation& s) { return s.Visualizations().at(0)->Describe(); }

}  // namespace

TEST_CASE("osmesa: a plain floor comes out in its colour where nothing stands") {
  RequirePlugin();
  const std::string dir = TempDir("floor");
  RunFor(Scene("width=\"160\" height=\"120\" period=\"1\" directory=\"" + dir + "\"", TopCamera(-1, -1, 1.5)), 0);
  const Image image = ReadPng(Frame(dir, 0));
  REQUIRE(image.width == 160);
  REQUIRE(image.height == 120);
  // Nothing stands within the view but the floor (the robot is at 0,0, out of sight): every
  // pixel is exactly the floor's colour, lighting does not touch it.
  CHECK(image.Count(kFloor) == 160 * 120);
}

TEST_CASE("osmesa: a red-lit foot-bot shows red LED pixels where it stands") {
  RequirePlugin();
  const std::string dir = TempDir("led");
  // The LEDs turn red in the first tick's act phase: tick 0 shows them off, tick 1 red.
  RunFor(Scene("width=\"160\" height=\"120\" period=\"1\" directory=\"" + dir + "\"", TopCamera(0, 0, 1.0)), 1);
  const Image off = ReadPng(Frame(dir, 0));
  const Image on = ReadPng(Frame(dir, 1));
  CHECK(off.Count(kRed) == 0);
  double cx, cy;
  const int red = on.Count(kRed, &cx, &cy);
  CHECK(red > 20);
  // The ring is centred on the robot, drawn at the image's centre.
  CHECK(std::abs(cx - 80) < 2.0);
  CHECK(std::abs(cy - 60) < 2.0);
  // Every red pixel lies on the LED ring's radius (0.085 m plus the LED's size) around it.
  double px, py;
  Project(0, 0, 1.0, 40, 160, 120, 0.1, 0, 0.1, &px, &py);
  const double ring_px = px - 80;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      if (on.At(x, y) == kRed) REQUIRE(std::hypot(x + 0.5 - 80, y + 0.5 - 60) < ring_px + 1);
  // The floor around is untouched.
  CHECK(on.At(5, 5) == kFloor);
  CHECK(on.At(150, 110) == kFloor);

  SECTION("green LEDs are green, not red") {
    const std::string green_dir = TempDir("led_green");
    RunFor(Scene("width=\"160\" height=\"120\" period=\"1\" directory=\"" + green_dir + "\"", TopCamera(0, 0, 1.0),
                 "green"),
           1);
    const Image green = ReadPng(Frame(green_dir, 1));
    CHECK(green.Count(kRed) == 0);
    CHECK(green.Count(kGreen) == red);
  }
}

TEST_CASE("osmesa: the <floor> entity's pattern is drawn where it lies") {
  RequirePlugin();
  const std::string dir = TempDir("floor_pattern");
  // A white floor with a black square of 0.6 m at (1, 1); the camera above the square's centre.
  const std::string floor = R"(<floor id="floor" source="pattern" color="white">
<rectangle center="1,1" size="0.6,0.6" color="black"/></floor>)";
  RunFor(Scene("width=\"160\" height=\"120\" period=\"1\" directory=\"" + dir + "\"", TopCamera(1, 1, 1.0), "red", 0,
               floor),
         0);
  const Image image = ReadPng(Frame(dir, 0));
  const Pixel black = {0, 0, 0}, white = {255, 255, 255};
  CHECK(image.At(80, 60) == black);
  // The square's edge, 0.3 m from its centre, where the projection puts it (cells of ~1 cm).
  double edge, y;
  Project(1, 1, 1.0, 40, 160, 120, 1.3, 1, 0, &edge, &y);
  CHECK(image.At(static_cast<int>(edge) - 2, 60) == black);
  CHECK(image.At(static_cast<int>(edge) + 2, 60) == white);
  CHECK(image.At(2, 2) == white);
  CHECK(image.Count(kFloor) == 0);  // the floor entity replaces floor_color
}

TEST_CASE("osmesa: a light is a glowing sphere in its colour") {
  RequirePlugin();
  const std::string dir = TempDir("light");
  const std::string light = R"(<light id="lamp" color="magenta"><body position="1,-1,0.5"/></light>)";
  RunFor(Scene("width=\"160\" height=\"120\" period=\"1\" directory=\"" + dir + "\"", TopCamera(1, -1, 1.5), "red", 0,
               light),
         0);
  const Image image = ReadPng(Frame(dir, 0));
  double cx, cy;
  const int n = image.Count({255, 0, 255}, &cx, &cy);
  // The core (radius 0.04 m) 1 m below the camera: about pi (0.04 f)^2 pixels, centred.
  CHECK(std::abs(cx - 80) < 1.5);
  CHECK(std::abs(cy - 60) < 1.5);
  const double f = 60 / std::tan(20 * 3.14159265358979323846 / 180);
  CHECK(n > 0.6 * 3.14159 * std::pow(0.04 * f, 2));
  // The halo brightens the floor around it, and fades out.
  const Pixel near = image.At(80 + static_cast<int>(0.07 * f), 60);
  CHECK(near != kFloor);
  CHECK(image.At(5, 5) == kFloor);
}

TEST_CASE("osmesa: a wall's pixels are where the wall is") {
  RequirePlugin();
  const std::string dir = TempDir("wall");
  const std::string wall = R"(<box id="wall" size="0.2,2,0.5"><body position="1,0,0"/></box>)";
  RunFor(Scene("width=\"160\" height=\"120\" period=\"1\" directory=\"" + dir + "\"", TopCamera(0.5, 0, 2.0, 60), "red",
               0, wall),
         0);
  const Image image = ReadPng(Frame(dir, 0));
  // The wall's top (z 0.5) spans x 0.9..1.1: its pixels are lit wood (red > green > blue),
  // and just beside it lies the floor.
  double left, right, y;
  Project(0.5, 0, 2.0, 60, 160, 120, 0.9, 0, 0.5, &left, &y);
  Project(0.5, 0, 2.0, 60, 160, 120, 1.1, 0, 0.5, &right, &y);
  int wall_pixels = 0;
  for (int x = static_cast<int>(left) + 1; x < static_cast<int>(right); ++x)
    for (int row : {20, 60, 100}) {
      const Pixel p = image.At(x, row);
      INFO("x " << x << " row " << row << ": " << p.r << "," << p.g << "," << p.b);
      CHECK(p != kFloor);
      CHECK(p.r > p.g);
      CHECK(p.g > p.b);
      ++wall_pixels;
    }
  CHECK(wall_pixels >= 3 * 8);
  // Beside the wall: floor (the wall's sides lean outwards in perspective, so leave a margin).
  double beside;
  Project(0.5, 0, 2.0, 60, 160, 120, 1.3, 0, 0.0, &beside, &y);
  CHECK(image.At(static_cast<int>(beside) + 2, 60) == kFloor);
  Project(0.5, 0, 2.0, 60, 160, 120, 0.75, 0, 0.0, &beside, &y);
  CHECK(image.At(static_cast<int>(beside) - 2, 60) == kFloor);
}

TEST_CASE("osmesa: moving and turning the camera moves the picture as expected") {
  RequirePlugin();
  // The robot stands at (0, 0); the cameras look at it from 1.5 m with different poses.
  auto red_centroid = [](const std::string& name, const std::string& camera, int* count = nullptr) {
    const std::string dir = TempDir(name);
    RunFor(Scene("width=\"160\" height=\"120\" period=\"1\" directory=\"" + dir + "\"", camera), 1);
    const Image image = ReadPng(Frame(dir, 1));
    double cx, cy;
    const int n = image.Count(kRed, &cx, &cy);
    if (count) *count = n;
    return std::make_pair(cx, cy);
  };
  double px, py;
  // Camera above (-0.3, 0): the robot appears 0.3 m to the right of the centre.
  auto [x1, y1] = red_centroid("cam_right", TopCamera(-0.3, 0, 1.5));
  Project(-0.3, 0, 1.5, 40, 160, 120, 0, 0, 0.1, &px, &py);
  CHECK(std::abs(x1 - px) < 2.0);
  CHECK(std::abs(y1 - 60) < 2.0);
  // Camera above (0, -0.3): the robot appears above the centre.
  auto [x2, y2] = red_centroid("cam_up", TopCamera(0, -0.3, 1.5));
  Project(0, -0.3, 1.5, 40, 160, 120, 0, 0, 0.1, &px, &py);
  CHECK(std::abs(x2 - 80) < 2.0);
  CHECK(std::abs(y2 - py) < 2.0);
  CHECK(y2 < 50);
  // Turned upside down (up = -y) above (-0.3, 0): the robot moves to the left.
  auto [x3, y3] = red_centroid(
      "cam_turned", "<camera position=\"-0.3,0,1.5\" look_at=\"-0.3,0,0\" up=\"0,-1,0\" fov=\"40\"/>");
  CHECK(std::abs(x3 - (160 - x1)) < 2.0);
  // Twice as close: the LED ring is twice as large, four times the pixels.
  int far_count = 0, near_count = 0;
  red_centroid("cam_far", TopCamera(0, 0, 1.6), &far_count);
  red_centroid("cam_near", TopCamera(0, 0, 0.85), &near_count);
  const double ratio = static_cast<double>(near_count) / far_count;
  CHECK(ratio > 3.0);
  CHECK(ratio < 5.5);
  // A narrower field of view magnifies the same way.
  int narrow_count = 0;
  red_centroid("cam_narrow", TopCamera(0, 0, 1.6, 20), &narrow_count);
  CHECK(narrow_count > 3 * far_count);
}

TEST_CASE("osmesa: every camera has its own folder of frames, one camera or none as several") {
  RequirePlugin();
  const std::string one = TempDir("one_camera");
  RunFor(Scene("width=\"32\" height=\"32\" period=\"1\" directory=\"" + one + "\"", TopCamera(0, 0, 1.0, 40, "id=\"top\"")), 1);
  CHECK(fs::exists(one + "/top/frame_00000001.png"));
  CHECK(!fs::exists(one + "/frame_00000001.png"));
  const std::string unnamed = TempDir("unnamed_camera");
  RunFor(Scene("width=\"32\" height=\"32\" period=\"1\" directory=\"" + unnamed + "\"", TopCamera(0, 0, 1.0)), 0);
  CHECK(fs::exists(unnamed + "/camera0/frame_00000000.png"));
  const std::string none = TempDir("no_camera");
  auto s = RunFor(Scene("width=\"32\" height=\"32\" period=\"1\" directory=\"" + none + "\"", ""), 0);
  CHECK(fs::exists(none + "/overview/frame_00000000.png"));
  CHECK_THAT(Describe(*s), ContainsSubstring("one folder per camera: overview/"));
}

TEST_CASE("osmesa: a follow camera keeps its robot in the middle, a fixed one sees it move") {
  RequirePlugin();
  const std::string dir = TempDir("follow");
  // 10 cm/s for 30 ticks of 0.1 s: the robot drives 0.3 m along +x. Two cameras: one folder each.
  const std::string cameras = TopCamera(0, 0, 1.5, 40, "id=\"fixed\"") +
                              "<camera id=\"chase\" follow=\"fb0\" position=\"0,0,1.5\" look_at=\"0,0,0\" up=\"0,1,0\" fov=\"40\"/>";
  auto s = RunFor(Scene("width=\"160\" height=\"120\" period=\"30\" directory=\"" + dir + "\"", cameras, "red", 10.0), 30);
  CHECK_THAT(Describe(*s), ContainsSubstring("one folder per camera: fixed/ chase/"));
  const double moved = s->GetSpace().Find("fb0")->body.position.x();
  REQUIRE(moved > 0.25);
  double cx, cy, px, py;
  // The chase camera: centred at tick 30 as at tick 0 (the LEDs are red from tick 1 on).
  ReadPng(Frame(dir + "/chase", 30)).Count(kRed, &cx, &cy);
  CHECK(std::abs(cx - 80) < 2.0);
  CHECK(std::abs(cy - 60) < 2.0);
  // The fixed camera: the robot has moved right by what the projection says.
  ReadPng(Frame(dir + "/fixed", 30)).Count(kRed, &cx, &cy);
  Project(0, 0, 1.5, 40, 160, 120, moved, 0, 0.1, &px, &py);
  CHECK(std::abs(cx - px) < 2.0);
  CHECK(cx > 100);
}

TEST_CASE("osmesa: identical seeds give identical frames, another seed another frame") {
  RequirePlugin();
  auto swarm = [](const std::string& dir, std::uint64_t seed, unsigned threads) {
    Experiment e;
    e.framework = "<framework><system threads=\"" + std::to_string(threads) +
                  "\"/><experiment length=\"0\" ticks_per_second=\"10\" random_seed=\"" + std::to_string(seed) +
                  "\"/></framework>";
    e.controllers = R"(<controllers><footbot_diffusion_controller id="fdc" library="libfootbot_diffusion">
<actuators><differential_steering/><leds/></actuators><sensors><footbot_proximity/></sensors>
<params velocity="10"/></footbot_diffusion_controller></controllers>)";
    e.arena = R"(<box id="wall" size="0.1,3,0.3"><body position="1.5,0,0"/></box>
<distribute><position method="uniform" min="-1.4,-1.4,0" max="1.4,1.4,0"/>
<orientation method="uniform" min="0,0,0" max="360,0,0"/>
<entity quantity="12" max_trials="100"><foot-bot id="fb"><controller config="fdc"/></foot-bot></entity></distribute>)";
    e.extra = "<visualization><osmesa width=\"160\" height=\"120\" period=\"20\" directory=\"" + dir +
              "\"><overlays ids=\"true\" trails=\"10\" rays=\"true\"/></osmesa></visualization>";
    RunFor(e.Text(), 40);
    return ReadFile(Frame(dir, 40));
  };
  const std::string a = swarm(TempDir("seed_a"), 5, 1);
  const std::string b = swarm(TempDir("seed_b"), 5, 2);
  const std::string c = swarm(TempDir("seed_c"), 6, 1);
  REQUIRE(a.size() > 1000);
  CHECK(a == b);  // same seed (and another thread count): the same bytes
  CHECK(a != c);
}

TEST_CASE("osmesa: with period 0 no OpenGL context is created, nor any folder") {
  RequirePlugin();
  const std::string dir = TempDir("period0");
  const std::string xml_path = dir + "/experiment.xml";
  auto write = [&](const std::string& period) {
    std::ofstream(xml_path) << Scene("width=\"32\" height=\"32\" period=\"" + period + "\" directory=\"" + dir +
                                         "/frames\"",
                                     "");
  };
  // The dynamic loader says which libraries each process maps (into PREFIX.<pid> files):
  // Mesa's must not be among them.
  auto run = [&](const std::string& period, const std::string& trace, std::string* output) {
    write(period);
    setenv("LD_DEBUG", "files", 1);
    setenv("LD_DEBUG_OUTPUT", (dir + "/" + trace).c_str(), 1);
    const int status = RunCli("run " + xml_path + " --out " + dir + " --ticks 3", output);
    unsetenv("LD_DEBUG");
    unsetenv("LD_DEBUG_OUTPUT");
    std::string mapped;
    for (const auto& f : fs::directory_iterator(dir))
      if (f.path().filename().string().rfind(trace + ".", 0) == 0) mapped += ReadFile(f.path().string());
    return std::make_pair(status, mapped);
  };
  std::string output, rendering;
  const auto [quiet_status, quiet_mapped] = run("0", "ld_quiet", &output);
  const auto [rendering_status, rendering_mapped] = run("1", "ld_rendering", &rendering);
  CHECK(quiet_status == 0);
  CHECK_THAT(quiet_mapped, ContainsSubstring("libswarmanoid_osmesa.so"));  // the plugin itself is loaded
  CHECK(quiet_mapped.find("libOSMesa") == std::string::npos);
  CHECK_THAT(output, ContainsSubstring("nothing rendered (period 0)"));
  // The same run with period 1 does map it: the check above can fail.
  CHECK(rendering_status == 0);
  CHECK_THAT(rendering_mapped, ContainsSubstring("libOSMesa"));
  CHECK(fs::exists(Frame(dir + "/frames", 3)));
}

TEST_CASE("osmesa: bad settings name the line and the attribute") {
  RequirePlugin();
  auto error = [](const std::string& attributes, const std::string& inside) {
    return LoadError(Scene(attributes, inside));
  };
  // Errors are located at the <osmesa> element's line.
  const std::string text = Scene("", "");
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("<osmesa")), '\n');
  CHECK_THAT(error("width=\"0\"", ""),
             ContainsSubstring("test.xml:" + std::to_string(line)) && ContainsSubstring("width"));
  CHECK_THAT(error("height=\"abc\"", ""), ContainsSubstring("height"));
  CHECK_THAT(error("perod=\"5\"", ""), ContainsSubstring("did you mean") && ContainsSubstring("period"));
  CHECK_THAT(error("", "<camra/>"), ContainsSubstring("camra"));
  CHECK_THAT(error("", "<camera follow=\"fb1\"/>"),
             ContainsSubstring("fb1") && ContainsSubstring("did you mean \"fb0\""));
  CHECK_THAT(error("", "<camera position=\"0,0,2\" look_at=\"0,0,0\" up=\"0,0,1\"/>"),
             ContainsSubstring("parallel") && ContainsSubstring("up"));
  CHECK_THAT(error("", "<camera position=\"1,1,1\" look_at=\"1,1,1\"/>"), ContainsSubstring("coincide"));
  CHECK_THAT(error("", "<camera fov=\"180\"/>"), ContainsSubstring("fov"));
  CHECK_THAT(error("", "<camera id=\"a\"/><camera id=\"a\"/>"), ContainsSubstring("two cameras"));
  CHECK_THAT(error("", "<overlays ids=\"yes please\"/>"), ContainsSubstring("ids"));
  CHECK_THAT(error("", "<overlays trail=\"5\"/>"), ContainsSubstring("trails"));
  CHECK_THAT(error("period=\"0\" video=\"x.mp4\"", ""), ContainsSubstring("video"));
  CHECK_THAT(error("prefix=\"a/b\"", ""), ContainsSubstring("prefix"));
  CHECK_THAT(error("compression=\"12\"", ""), ContainsSubstring("compression"));
  // A folder that cannot be made: under a regular file.
  const std::string dir = TempDir("bad_dir");
  std::ofstream(dir + "/file") << "x";
  CHECK_THAT(error("directory=\"" + dir + "/file/frames\"", ""),
             ContainsSubstring("directory") && ContainsSubstring("cannot create"));
  // A snapshot onto a folder (a missing folder inside the output folder is made).
  CHECK_THAT(error("period=\"0\" snapshot=\"" + dir + "\"", ""), ContainsSubstring("snapshot") && ContainsSubstring("it is a folder"));
  // The ffmpeg program is a name on the PATH, never a path (an experiment file runs no program by path).
  CHECK_THAT(error("ffmpeg=\"./ffmpeg\"", ""), ContainsSubstring("ffmpeg") && ContainsSubstring("a program on the PATH"));
}

TEST_CASE("osmesa: without ffmpeg the frames stay, with one warning") {
  RequirePlugin();
  const std::string dir = TempDir("video");
  std::string warnings;
  Log::SetSink([&](LogLevel level, const std::string& line) {
    if (level >= LogLevel::kWarning) warnings += line + "\n";
  });
  const std::string cameras = TopCamera(0, 0, 1.5, 40, "id=\"a\"") + TopCamera(0, 0, 1.0, 40, "id=\"b\"");
  RunFor(Scene("width=\"32\" height=\"32\" period=\"1\" directory=\"" + dir + "\" video=\"" + dir +
                   "/run.mp4\" ffmpeg=\"swarmanoid-no-such-ffmpeg\"",
               cameras),
         3);
  Log::SetSink({});
  // One warning for both cameras, naming the folder; every frame is still there.
  CHECK_THAT(warnings, ContainsSubstring("ffmpeg not found: frames kept in " + dir));
  CHECK(warnings.find("ffmpeg not found") == warnings.rfind("ffmpeg not found"));
  for (const char* camera : {"a", "b"})
    for (int tick = 0; tick <= 3; ++tick) CHECK(fs::exists(Frame(dir + "/" + camera, tick)));
  CHECK(!fs::exists(dir + "/run_a.mp4"));

  SECTION("with ffmpeg on the PATH, a video") {
    if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
      SUCCEED("ffmpeg is not installed here: no video to check");
      return;
    }
    const std::string video_dir = TempDir("video_ffmpeg");
    NoWarnings no_warnings;
    RunFor(Scene("width=\"64\" height=\"48\" period=\"1\" directory=\"" + video_dir + "\" video=\"" + video_dir +
                     "/run.mp4\"",
                 TopCamera(0, 0, 1.0)),
           5);
    no_warnings.Check();
    CHECK(fs::file_size(video_dir + "/run.mp4") > 100);
  }
}

namespace {

// A controller whose state machine moves from "wander" to "rest" at tick 3.
class FsmController : public CCI_Controller {
 public:
  void Init(const ConfigNode&) override {}
  void ControlStep() override {
    if (Tick() == 1) StateChanges().push_back({Tick(), "main", "", "wander", "start"});
    if (Tick() == 3) StateChanges().push_back({Tick(), "main", "wander", "rest", "tired"});
  }
};

}  // namespace

TEST_CASE("osmesa: overlays draw ids, trails and FSM state tags") {
  RequirePlugin();
  auto run = [](const std::string& name, const std::string& overlays, double speed, std::uint64_t ticks) {
    const std::string dir = TempDir(name);
    Experiment e;
    e.controllers = R"(<controllers><osmesa_test_fsm id="fsm"><actuators><leds/></actuators></osmesa_test_fsm>
<test_wheels_controller id="wc" library="libtest_controllers"><actuators><differential_steering/><leds/></actuators>
<params left=")" + std::to_string(speed) + "\" right=\"" + std::to_string(speed) + R"("/></test_wheels_controller></controllers>)";
    e.arena = R"(<foot-bot id="fb0"><body position="0,0,0"/><controller config="wc"/></foot-bot>
<foot-bot id="fb1"><body position="0,0.5,0"/><controller config="fsm"/></foot-bot>)";
    e.extra = "<visualization><osmesa floor_color=\"10,200,30\" width=\"160\" height=\"120\" period=\"1\" directory=\"" +
              dir + "\">" + TopCamera(0, 0.2, 2.0) + "<overlays " + overlays + "/></osmesa></visualization>";
    auto doc = ConfigDocument::Parse(e.Text(), "test.xml");
    sim::Simulation s;
    s.Registry().Add({.kind = "controller", .name = "osmesa_test_fsm", .short_description = "test"},
                     [] { return std::unique_ptr<Plugin>(std::make_unique<FsmController>()); });
    s.Load(doc, WithTestOutputs({}));
    for (std::uint64_t i = 0; i < ticks; ++i) s.Step();
    s.Finish();
    return dir;
  };
  auto differing = [](const Image& a, const Image& b) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) n += a.At(x, y) != b.At(x, y);
    return n;
  };
  const Pixel white = {255, 255, 255};

  SECTION("ids: white letters above each robot") {
    const Image plain = ReadPng(Frame(run("ids_off", "ids=\"false\"", 0, 0), 0));
    const Image ids = ReadPng(Frame(run("ids_on", "ids=\"true\"", 0, 0), 0));
    CHECK(plain.Count(white) == 0);
    double cx, cy;
    CHECK(ids.Count(white, &cx, &cy) > 20);
    double px, py;
    Project(0, 0.2, 2.0, 40, 160, 120, 0, 0.25, 0.15, &px, &py);  // between the two robots
    CHECK(std::abs(cx - px) < 8);
  }
  SECTION("trails: a line behind a moving robot, none without") {
    // 30 ticks at 10 cm/s: from (0, 0) to (0.3, 0); the body's rear is at x = 0.215.
    const std::string without = run("trail_off", "trails=\"0\"", 10, 30);
    const std::string with = run("trail_on", "trails=\"50\"", 10, 30);
    const Image a = ReadPng(Frame(without, 30)), b = ReadPng(Frame(with, 30));
    double px, py;
    Project(0, 0.2, 2.0, 40, 160, 120, 0.1, 0, 0, &px, &py);
    CHECK(a.At(static_cast<int>(px), static_cast<int>(py)) == kFloor);
    CHECK(differing(a, b) > 0);
    int trail = 0;
    for (int dy = -1; dy <= 1; ++dy) trail += b.At(static_cast<int>(px), static_cast<int>(py) + dy) != kFloor;
    CHECK(trail > 0);
  }
  SECTION("fsm: a tag and a legend once the state is known, recoloured when it changes") {
    const std::string dir = run("fsm", "fsm=\"true\"", 0, 4);
    const Image before = ReadPng(Frame(dir, 0));  // no state reported yet
    const Image wander = ReadPng(Frame(dir, 1));
    const Image rest = ReadPng(Frame(dir, 3));
    const Image still = ReadPng(Frame(dir, 4));
    CHECK(differing(before, wander) > 0);
    CHECK(differing(wander, rest) > 0);
    CHECK(differing(rest, still) == 0);  // no change, no difference
  }
}

TEST_CASE("osmesa: swarmanoid render writes one frame of an experiment at a tick") {
  RequirePlugin();
  const std::string dir = TempDir("render");
  const std::string xml = dir + "/experiment.xml";
  // The experiment's own outputs (a text file, a frame series) must not be written.
  Experiment e;
  e.framework = R"(<framework><experiment length="1" ticks_per_second="10"/></framework>)";  // 10 ticks
  e.controllers = R"(<controllers><test_wheels_controller id="wc" library="libtest_controllers">
<actuators><differential_steering/><leds/></actuators><params left="10" right="10" color="red"/></test_wheels_controller></controllers>)";
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0"/><controller config="wc"/></foot-bot>)";
  e.extra = "<visualization><text file=\"" + dir + "/poses.csv\"/><osmesa floor_color=\"10,200,30\" width=\"64\" height=\"48\" period=\"1\" directory=\"" +
            dir + "/series\">" + TopCamera(0, 0, 1.0, 40, "id=\"top\"") + TopCamera(1.2, 1.2, 1.0, 40, "id=\"away\"") +
            "</osmesa></visualization>";
  std::ofstream(xml) << e.Text();
  std::string output;

  // The length is 10 ticks: tick 15 is fine, the run goes on to it.
  REQUIRE(RunCli("render " + xml + " --tick 15 --out " + dir + "/a.png", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("tick 15"));
  const Image a = ReadPng(dir + "/a.png");
  CHECK(a.width == 64);
  CHECK(a.height == 48);
  CHECK(!fs::exists(dir + "/poses.csv"));
  CHECK(!fs::exists(dir + "/series"));
  // Camera "top" (the first) follows nothing: after 1.5 s at 10 cm/s the robot is 0.15 m right.
  double cx, cy;
  CHECK(a.Count(kRed, &cx, &cy) > 0);
  CHECK(cx > 38);

  // --camera, --width/--height.
  REQUIRE(RunCli("render " + xml + " --tick 1 --camera away --width 40 --height 30 --out " + dir + "/b.png", &output) == 0);
  const Image b = ReadPng(dir + "/b.png");
  CHECK(b.width == 40);
  CHECK(b.Count(kRed) == 0);
  CHECK(b.Count(kFloor) == 40 * 30);

  // No <osmesa> in the file: an overview of the arena.
  Experiment plain = e;
  plain.extra = "";
  std::ofstream(dir + "/plain.xml") << plain.Text();
  REQUIRE(RunCli("render " + dir + "/plain.xml --width 64 --height 48 --overlays ids,trails=5 --out " + dir + "/c.png",
                 &output) == 0);
  CHECK(ReadPng(dir + "/c.png").width == 64);

  // Mistakes: clear messages, non-zero exits.
  CHECK(RunCli("render " + xml + " --tick 1 --out " + dir + "/missing/x.png", &output) == 1);
  CHECK_THAT(output, ContainsSubstring(dir + "/missing/x.png") && ContainsSubstring("does not exist"));
  CHECK(RunCli("render " + xml + " --tick 1 --out " + dir, &output) == 1);
  CHECK_THAT(output, ContainsSubstring("folder"));
  CHECK(RunCli("render " + xml + " --tick 1", &output) == 2);
  CHECK_THAT(output, ContainsSubstring("--out"));
  CHECK(RunCli("render " + xml + " --camera side --out " + dir + "/d.png", &output) == 2);
  CHECK_THAT(output, ContainsSubstring("top away"));
  CHECK(RunCli("render " + xml + " --overlays idz --out " + dir + "/d.png", &output) == 2);
  CHECK_THAT(output, ContainsSubstring("idz"));
}
