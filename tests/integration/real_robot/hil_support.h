#pragma once
// Helpers for the real_robot tests: child processes with a deadline, free loopback ports, the
// experiment the HIL runs use, and trajectory comparison of text-output CSV files.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "integration/harness.h"

extern char** environ;

// Where the robot executables are (real_robot/cmake/host_build.cmake defines these for the
// test target; the fallbacks match its layout).
#ifndef SWARMANOID_HOST_ROBOT_DIR
#define SWARMANOID_HOST_ROBOT_DIR SWARMANOID_BINARY_DIR "/bin"
#endif

namespace swarmanoid::testing::hil {

namespace fs = std::filesystem;

inline std::string HostRobot(const std::string& controller) {
  return std::string(SWARMANOID_HOST_ROBOT_DIR) + "/" + controller + "_robot";
}

// A child process whose stdout and stderr go to a file, waited for with a deadline.
class Process {
 public:
  Process(std::vector<std::string> argv, std::string output_file) : output_(std::move(output_file)) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, output_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    const int rc = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) pid_ = -1;
    command_ = argv.empty() ? "" : argv[0];
  }
  ~Process() {
    if (pid_ > 0 && status_ < 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  bool Started() const { return pid_ > 0; }
  // The exit status; -1 if it had to be killed at the deadline, -2 if killed by a signal.
  int Wait(double timeout_s) {
    if (status_ >= 0 || pid_ <= 0) return status_ >= 0 ? Code() : -3;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        status_ = status;
        return Code();
      }
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        status_ = status;
        timed_out_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  void Signal(int signal) {
    if (pid_ > 0 && status_ < 0) kill(pid_, signal);
  }
  pid_t Pid() const { return pid_; }
  std::string Output() const { return ReadFile(output_); }

 private:
  int Code() const {
    if (timed_out_) return -1;
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -2;
  }
  pid_t pid_ = -1;
  int status_ = -1;
  bool timed_out_ = false;
  std::string output_, command_;
};

// A loopback TCP port nothing listens on right now (the kernel's choice, then released).
inline int FreeLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t size = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size);
  const int port = ntohs(a.sin_port);
  close(fd);
  return port;
}

// A fresh folder for one test's files, removed afterwards (kept when SWARMANOID_KEEP_TEST_FILES
// is set, to look at the logs).
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("swarmanoid_hil_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    if (!std::getenv("SWARMANOID_KEEP_TEST_FILES")) fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  operator const fs::path&() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The HIL experiment: fb0 in the middle of an arena with walls, pillars and eight other
// foot-bots, so that its proximity sensors see robots and walls; text output every tick.
// `controller` is the <controllers> content.
inline std::string HilExperiment(const std::string& controller, const fs::path& csv, std::uint64_t seed = 11) {
  return R"(<?xml version="1.0"?>
<swarmanoid-configuration>
  <framework>
    <system threads="2"/>
    <experiment length="0" ticks_per_second="10" random_seed=")" + std::to_string(seed) + R"("/>
  </framework>
  <controllers>
)" + controller + R"(
  </controllers>
  <arena size="3,3,1" center="0,0,0.5">
    <box id="wall_n" size="3,0.1,0.5" movable="false"><body position="0,1.45,0"/></box>
    <box id="wall_s" size="3,0.1,0.5" movable="false"><body position="0,-1.45,0"/></box>
    <box id="wall_e" size="0.1,3,0.5" movable="false"><body position="1.45,0,0"/></box>
    <box id="wall_w" size="0.1,3,0.5" movable="false"><body position="-1.45,0,0"/></box>
    <cylinder id="c1" radius="0.15" height="0.5" movable="false"><body position="0.6,0.6,0"/></cylinder>
    <cylinder id="c2" radius="0.15" height="0.5" movable="false"><body position="-0.6,-0.6,0"/></cylinder>
    <foot-bot id="fb0"><body position="0,0,0" orientation="45,0,0"/><controller config="c"/></foot-bot>
    <distribute>
      <position method="uniform" min="-1.2,-1.2,0" max="1.2,1.2,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="8" max_trials="200" base_num="1">
        <foot-bot id="fb"><controller config="c"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization><text file=")" + csv.string() + R"(" period="1"/></visualization>
</swarmanoid-configuration>
)";
}

inline const char* kMonolithicController = R"(    <footbot_diffusion_controller id="c" library="libfootbot_diffusion">
      <actuators><differential_steering implementation="default"/><leds implementation="default"/></actuators>
      <sensors><footbot_proximity implementation="default"/></sensors>
      <params alpha="7.5" delta="0.1" velocity="10"/>
    </footbot_diffusion_controller>)";

inline const char* kBehaviorController = R"(    <footbot_diffusion_bt_controller id="c" library="libfootbot_diffusion_bt">
      <actuators><differential_steering implementation="default"/><leds implementation="default"/></actuators>
      <sensors><footbot_proximity implementation="default"/></sensors>
      <params/>
    </footbot_diffusion_bt_controller>)";

// A simulator run and a robot run side by side (the simulator first: it listens), each with a
// deadline; statuses as Process::Wait.
struct PairResult {
  int simulator = -3, robot = -3;
  std::string simulator_output, robot_output;
};
inline PairResult RunPair(const fs::path& dir, std::vector<std::string> simulator_args,
                          std::vector<std::string> robot_args, double timeout_s = 40) {
  Process simulator(std::move(simulator_args), (dir / "simulator.log").string());
  Process robot(std::move(robot_args), (dir / "robot.log").string());
  PairResult r;
  r.robot = robot.Wait(timeout_s);
  r.simulator = simulator.Wait(timeout_s);
  r.simulator_output = simulator.Output();
  r.robot_output = robot.Output();
  return r;
}

// One robot's rows of a text-output CSV (tick,id,type,x,y,z,yaw,leds), by tick.
struct PoseRow {
  std::string line;
  double x = 0, y = 0, yaw = 0;
};
inline std::map<std::uint64_t, PoseRow> RobotRows(const std::string& csv, const std::string& id) {
  std::map<std::uint64_t, PoseRow> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) f.push_back(field);
    if (f.size() < 7 || f[1] != id) continue;
    PoseRow row{line, std::stod(f[3]), std::stod(f[4]), std::stod(f[6])};
    rows[std::stoull(f[0])] = row;
  }
  return rows;
}

// How two runs' trajectories of one robot compare.
struct TrajectoryDiff {
  std::size_t ticks = 0;            // rows compared
  std::size_t differing_rows = 0;   // rows whose text differs at all (pose or LEDs)
  std::int64_t first_difference = -1;  // tick, -1 when none
  double max_position_m = 0;        // largest |dp| over the run, m
};
inline TrajectoryDiff CompareTrajectories(const std::map<std::uint64_t, PoseRow>& a,
                                          const std::map<std::uint64_t, PoseRow>& b) {
  TrajectoryDiff d;
  for (const auto& [tick, ra] : a) {
    auto it = b.find(tick);
    if (it == b.end()) continue;
    ++d.ticks;
    const PoseRow& rb = it->second;
    if (ra.line != rb.line) {
      ++d.differing_rows;
      if (d.first_difference < 0) d.first_difference = static_cast<std::int64_t>(tick);
    }
    d.max_position_m = std::max(d.max_position_m, std::hypot(ra.x - rb.x, ra.y - rb.y));
  }
  return d;
}

}  // namespace swarmanoid::testing::hil
