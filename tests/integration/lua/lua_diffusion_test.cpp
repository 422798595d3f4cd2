// Lua controllers reproduce the C++ behavior controller exactly: experiments/lua_diffusion.xml
// (behaviors composed in Lua), the plain-Lua rewrite, a Lua behavior inside a C++ sequence and
// inside a script, all compared with footbot_diffusion_bt_controller tick by tick, bit for bit.
#include <catch2/generators/catch_generators.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "integration/lua/lua_test_helpers.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;
using namespace swarmanoid::testing::lua;

namespace {

const std::string kLuaDiffusion = kSource + "/experiments/lua_diffusion.xml";

std::string WithScript(const std::string& text, const std::string& script) {
  return std::regex_replace(text, std::regex("script=\"[^\"]*\""), "script=\"" + script + "\"");
}

}  // namespace

TEST_CASE("lua_diffusion.xml drives exactly as footbot_diffusion_bt_controller, tick by tick") {
  NoWarnings no_warnings;
  const std::string text = LuaDiffusionText();
  auto in_lua = Load(text, {}, kLuaDiffusion);
  auto in_cpp = Load(WithController(text, kBtOpen, kBtClose), {}, kLuaDiffusion);
  REQUIRE(in_lua->GetSpace().Robots().size() == 21);
  RequireSameTrajectories(*in_lua, *in_cpp, 600);
  no_warnings.Check();
}

TEST_CASE("the plain-Lua diffusion drives exactly as the C++ behaviors, for both avoidance methods") {
  const std::string params = GENERATE(
      std::string(R"(<params random_walk_max_speed="8" obstacle_avoidance_threshold="0.15"/>)"),
      std::string(R"(<params random_walk_min_rotation_ticks="3" obstacle_avoidance_method="dummy" obstacle_avoidance_threshold="0.3"/>)"));
  INFO(params);
  const std::string text = std::regex_replace(LuaDiffusionText(), std::regex("<params [^>]*/>"), params);
  auto in_lua = Load(WithScript(text, "../user/controllers/diffusion_pure.lua"), {}, kLuaDiffusion);
  auto in_cpp = Load(WithController(text, kBtOpen, kBtClose), {}, kLuaDiffusion);
  RequireSameTrajectories(*in_lua, *in_cpp, 400);
}

TEST_CASE("a Lua controller gives the same run for any thread count") {
  const std::string text = WithScript(LuaDiffusionText(), "../user/controllers/diffusion_pure.lua");
  sim::RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  auto a = Load(text, one, kLuaDiffusion);
  auto b = Load(text, two, kLuaDiffusion);
  RequireSameTrajectories(*a, *b, 300);
}

TEST_CASE("a C++ sequence with a Lua sub-behavior drives exactly as the C++ diffusion") {
  // random_walk (C++), then user/controllers/obstacle_avoidance.lua as a lua_behavior.
  const std::string text = LuaDiffusionText();
  const std::string sequence = WithController(
      text, R"(<footbot_lua_sequence_controller id="lc" library="libfootbot_lua_sequence">)",
      "</footbot_lua_sequence_controller>",
      R"(<params random_walk_max_speed="8" lua_behavior_script="user/controllers/obstacle_avoidance.lua" lua_behavior_threshold="0.15"/>)");
  auto with_lua = Load(sequence, {}, kLuaDiffusion);
  auto in_cpp = Load(WithController(text, kBtOpen, kBtClose), {}, kLuaDiffusion);
  RequireSameTrajectories(*with_lua, *in_cpp, 400);
}

TEST_CASE("a script composing a C++ behavior and a Lua behavior drives as the C++ diffusion") {
  const std::string text = LuaDiffusionText();
  auto nested = Load(WithScript(text, kSource + "/" + kScripts + "nested_diffusion.lua"), {}, kLuaDiffusion);
  auto in_cpp = Load(WithController(text, kBtOpen, kBtClose), {}, kLuaDiffusion);
  RequireSameTrajectories(*nested, *in_cpp, 300);
}

TEST_CASE("the command line writes the same text output for the Lua and the C++ diffusion") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("swarmanoid_lua_cli_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string original = ReadFile(kLuaDiffusion);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  // Outside the repository the script needs its full path.
  const std::string lua_text = std::regex_replace(
      WithScript(original, kSource + "/user/controllers/diffusion.lua"), std::regex("lua_diffusion\\.csv"),
      (dir / "lua.csv").string());
  const std::string cpp_text = std::regex_replace(WithController(original, kBtOpen, kBtClose),
                                                  std::regex("lua_diffusion\\.csv"), (dir / "cpp.csv").string());
  std::string output;
  REQUIRE(RunCli("run " + write("lua.xml", lua_text) + " --out " + dir.string() + " --ticks 200 --quiet", &output) == 0);
  INFO(output);
  REQUIRE(RunCli("run " + write("cpp.xml", cpp_text) + " --out " + dir.string() + " --ticks 200 --quiet", &output) == 0);
  const std::string lua_csv = ReadFile((dir / "lua.csv").string());
  const std::string cpp_csv = ReadFile((dir / "cpp.csv").string());
  CHECK(std::count(lua_csv.begin(), lua_csv.end(), '\n') > 21 * 20);
  CHECK(lua_csv == cpp_csv);
  fs::remove_all(dir);
}
