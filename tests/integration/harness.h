#pragma once
// Helpers for integration tests: experiments from raw strings, run in-process with the real
// plugin libraries (found through SWARMANOID_PLUGIN_PATH, which ctest sets).
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "common/configuration/config_node.h"
#include "common/logging/log.h"
#include "simulator/simulation.h"

namespace swarmanoid::testing {

using Catch::Matchers::ContainsSubstring;

// A valid experiment with holes to fill: controllers, arena content, engines, extras.
struct Experiment {
  std::string framework = R"(<framework><system threads="1"/><experiment length="10" ticks_per_second="10" random_seed="1"/></framework>)";
  std::string controllers = R"(<controllers>
  <test_wheels_controller id="wc" library="libtest_controllers">
    <actuators><differential_steering implementation="default"/><leds implementation="default"/></actuators>
    <sensors><footbot_proximity implementation="default"/></sensors>
    <params left="5" right="5"/>
  </test_wheels_controller>
</controllers>)";
  std::string arena_attributes = R"(size="4,4,1" center="0,0,0.5")";
  std::string arena = R"(<foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>)";
  std::string engines = R"(<physics_engines><kinematics2d id="k2d"/></physics_engines>)";
  std::string extra;

  std::string Text() const {
    return "<swarmanoid-configuration>\n" + framework + "\n" + controllers + "\n<arena " + arena_attributes +
           ">\n" + arena + "\n</arena>\n" + engines + "\n" + extra + "\n</swarmanoid-configuration>\n";
  }
};

// Tests name their outputs by absolute paths in the system's temporary folder: unless `options`
// says otherwise, that folder is the output folder (outputs may not leave it).
inline sim::RunOptions WithTestOutputs(sim::RunOptions options) {
  if (options.output_dir.empty()) options.output_dir = std::filesystem::temp_directory_path().string();
  return options;
}

inline std::unique_ptr<sim::Simulation> Load(const std::string& xml, const sim::RunOptions& options = {},
                                             const std::string& name = "test.xml") {
  auto doc = ConfigDocument::Parse(xml, name);
  auto simulation = std::make_unique<sim::Simulation>();
  simulation->Load(doc, WithTestOutputs(options));
  return simulation;
}

// The message of the InputError that loading `xml` throws; fails the test if none is thrown.
inline std::string LoadError(const std::string& xml, const std::string& name = "test.xml") {
  try {
    auto doc = ConfigDocument::Parse(xml, name);
    sim::Simulation simulation;
    simulation.Load(doc, WithTestOutputs({}));
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected loading to fail");
  return "";
}

// Runs the command line; returns the exit status and fills `output` with stdout+stderr.
inline int RunCli(const std::string& arguments, std::string* output = nullptr) {
  static int counter = 0;
  const std::string out_file = (std::filesystem::temp_directory_path() /
                                ("swarmanoid_cli_" + std::to_string(getpid()) + "_" + std::to_string(counter++)))
                                   .string();
  const std::string command = std::string(SWARMANOID_CLI) + " " + arguments + " > " + out_file + " 2>&1";
  const int status = std::system(command.c_str());
  if (output) {
    std::ifstream in(out_file);
    std::stringstream ss;
    ss << in.rdbuf();
    *output = ss.str();
  }
  std::remove(out_file.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Fails the test on any warning or error logged while it lives.
class NoWarnings {
 public:
  NoWarnings() {
    Log::SetSink([this](LogLevel level, const std::string& line) {
      if (level >= LogLevel::kWarning) unexpected_ += line + "\n";
    });
  }
  ~NoWarnings() { Log::SetSink({}); }
  void Check() const { INFO(unexpected_); CHECK(unexpected_.empty()); }

 private:
  std::string unexpected_;
};

}  // namespace swarmanoid::testing
