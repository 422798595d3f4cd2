// The controllers cross-compiled for the robots' i.MX31 boards (ARM1136: ARMv6 + VFPv2), run
// under qemu-arm and connected by HIL to a simulator run: fb0's trajectory must be the one the
// in-simulator plugin gives with the same seed, bit for bit, over 1000 ticks. The build machine's
// maths library and the board's are compared too, to show where they differ (and by how much).
//
// The ARM executables come from the main build (real_robot/cmake/host_build.cmake builds them as
// an external project when Debian's armel cross compiler is installed: scripts/setup).
#include <catch2/catch_test_macros.hpp>

#include <cstdio>
#include <map>

#include "integration/real_robot/hil_support.h"

#ifndef SWARMANOID_LIBM_PROBE
#define SWARMANOID_LIBM_PROBE SWARMANOID_BINARY_DIR "/bin/swarmanoid_libm_probe"
#endif

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::hil;

namespace {

bool OnPath(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// Output of a shell command (stdout and stderr).
std::string Capture(const std::string& command) {
  std::string out;
  if (FILE* p = popen((command + " 2>&1").c_str(), "r")) {
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, p)) > 0) out.append(buffer, n);
    pclose(p);
  }
  return out;
}

// The ARM build's folder, or SKIP when this machine cannot build or run ARM code.
std::string ArmDir() {
#ifndef SWARMANOID_ARM_ROBOT_DIR
  SKIP("the ARM cross compiler arm-linux-gnueabi-g++ was not found when the build was configured: install "
       "scripts/packages/cross.txt (scripts/setup) and reconfigure");
  return "";
#else
  if (!OnPath("qemu-arm")) SKIP("qemu-arm is not installed (package qemu-user, scripts/packages/cross.txt)");
  return SWARMANOID_ARM_ROBOT_DIR;
#endif
}

std::string ArmRobot(const std::string& controller) {
  const std::string exe = ArmDir() + "/" + controller + "_robot";
  if (!fs::exists(exe)) FAIL(exe << " is missing: build the target swarmanoid_robot_arm (or scripts/build_robot " << controller << ")");
  return exe;
}

}  // namespace

TEST_CASE("real_robot: the cross-compiled controllers are static ARMv6 executables with VFP", "[arm]") {
  for (const char* controller : {"footbot_diffusion", "footbot_diffusion_bt"}) {
    const std::string exe = ArmRobot(controller);
    INFO(exe);
    const std::string file = Capture("file -b " + exe);
    CHECK_THAT(file, ContainsSubstring("ELF 32-bit LSB executable, ARM, EABI5"));
    CHECK_THAT(file, ContainsSubstring("statically linked"));
    const std::string attributes = Capture("readelf -A " + exe);
    CHECK_THAT(attributes, ContainsSubstring("Tag_CPU_arch: v6"));
    CHECK_THAT(attributes, ContainsSubstring("Tag_FP_arch: VFPv2"));
    // And the core runs it: the version line, under the ARM1136's emulation.
    CHECK_THAT(Capture("qemu-arm -cpu arm1136-r2 " + exe + " --version"),
               ContainsSubstring("swarmanoid robot runtime for the foot-bot, HIL protocol 1"));
  }
}

TEST_CASE("real_robot: under qemu-arm, fb0 follows the in-simulator plugin's trajectory over 1000 ticks", "[arm]") {
  for (const char* which : {"footbot_diffusion", "footbot_diffusion_bt"}) {
    DYNAMIC_SECTION(which) {
      const bool mono = std::string(which) == "footbot_diffusion";
      const std::string exe = ArmRobot(which);
      const TempDir dir(std::string("arm_") + which);
      const std::string controller = mono ? kMonolithicController : kBehaviorController;
      WriteFile(dir / "ref.xml", HilExperiment(controller, dir / "ref.csv"));
      WriteFile(dir / "hil.xml", HilExperiment(controller, dir / "hil.csv"));
      REQUIRE(RunCli("run " + (dir / "ref.xml").string() + " --out " + (dir / "ref.xml").parent_path().string() + " --ticks 1000 --quiet") == 0);

      const std::string port = std::to_string(FreeLoopbackPort());
      const auto r = RunPair(dir,
                             {SWARMANOID_CLI, "run", (dir / "hil.xml").string(), "--out", fs::path(dir).string(), "--ticks", "1000", "--quiet", "--hil",
                              "fb0@" + port, "--hil-timeout", "20"},
                             {"qemu-arm", "-cpu", "arm1136-r2", exe, "--config", (dir / "hil.xml").string(), "--hil",
                              "127.0.0.1:" + port},
                             45);
      INFO(r.simulator_output);
      INFO(r.robot_output);
      REQUIRE(r.simulator == 0);
      REQUIRE(r.robot == 0);
      CHECK_THAT(r.robot_output, ContainsSubstring("for 1000 ticks; ControlStep mean"));

      const std::string ref = ReadFile((dir / "ref.csv").string());
      const std::string hil = ReadFile((dir / "hil.csv").string());
      const auto diff = CompareTrajectories(RobotRows(ref, "fb0"), RobotRows(hil, "fb0"));
      INFO("fb0: " << diff.ticks << " rows compared, " << diff.differing_rows << " differ (first at tick "
                   << diff.first_difference << "), max position difference " << diff.max_position_m << " m");
      REQUIRE(diff.ticks == 1001);
      // The bound the issue sets where the maths libraries would make identity impossible...
      CHECK(diff.max_position_m < 1e-9);
      // ... and what is achieved: the controller sees the simulator's very bytes and decides the
      // same, so every row of every robot is the same text.
      CHECK(diff.differing_rows == 0);
      CHECK(hil == ref);
    }
  }
}

TEST_CASE("real_robot: the board's maths library differs from the build machine's by at most one ulp", "[arm]") {
  const std::string arm_probe = ArmDir() + "/swarmanoid_libm_probe";
  if (!fs::exists(arm_probe)) FAIL(arm_probe << " is missing: build the target swarmanoid_robot_arm");
  const std::string host = Capture(std::string(SWARMANOID_LIBM_PROBE) + " 20000");
  const std::string arm = Capture("qemu-arm -cpu arm1136-r2 " + arm_probe + " 20000");
  // "<name> <index> <bits>" per line; both sides print the same names and indices.
  auto parse = [](const std::string& text) {
    std::vector<std::pair<std::string, unsigned long long>> values;
    std::istringstream in(text);
    std::string name, bits;
    long index = 0;
    while (in >> name >> index >> bits) values.emplace_back(name + " " + std::to_string(index), std::stoull(bits, nullptr, 16));
    return values;
  };
  const auto hv = parse(host), av = parse(arm);
  REQUIRE(hv.size() == 200000);
  REQUIRE(av.size() == hv.size());
  std::map<std::string, long> differing, max_ulp, count;
  bool aligned = true;
  for (std::size_t i = 0; i < hv.size(); ++i) {
    aligned = aligned && hv[i].first == av[i].first;
    const std::string name = hv[i].first.substr(0, hv[i].first.find(' '));
    ++count[name];
    const auto x = static_cast<long long>(hv[i].second), y = static_cast<long long>(av[i].second);
    if (x != y) {
      ++differing[name];
      max_ulp[name] = std::max<long>(max_ulp[name], static_cast<long>(std::llabs(x - y)));
    }
  }
  REQUIRE(aligned);
  REQUIRE(count["sin"] == 20000);
  std::string table;
  for (const auto& [name, n] : count)
    table += name + ": " + std::to_string(differing[name]) + " of " + std::to_string(n) + " differ, max " +
             std::to_string(max_ulp[name]) + " ulp\n";
  INFO(table);
  // The random stream's own arithmetic is exact on both: the controller's draws are the same.
  CHECK(differing["uniform"] == 0);
  CHECK(differing["uniform_int"] == 0);
  // sqrt is IEEE-exact, hypot correctly rounded in glibc on both.
  CHECK(differing["sqrt"] == 0);
  // The transcendental functions may round differently (x86-64 glibc runs FMA code paths), but
  // never by more than one unit in the last place.
  for (const char* name : {"sin", "cos", "atan2", "hypot", "log", "exp", "gaussian"}) {
    INFO(name);
    CHECK(max_ulp[name] <= 1);
  }
}
