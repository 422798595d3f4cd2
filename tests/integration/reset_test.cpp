// Simulation::Reset(seed): back to tick 0, the same as a fresh load of the experiment with that
// seed (exact poses, LED colours and state changes, tick by tick), for the repository's
// experiments of every kind; a hundred resets in one process without growing the heap; and the
// cases that cannot reset, each with its message.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <malloc.h>

#include <cstring>
#include <filesystem>
#include <regex>
#include <string>

#include "integration/harness.h"
#include "simulator/entity.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SWARMANOID_RESET_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SWARMANOID_RESET_TEST_ASAN 1
#endif
#ifdef SWARMANOID_RESET_TEST_ASAN
#include <sanitizer/allocator_interface.h>
#endif

using namespace swarmanoid;
using namespace swarmanoid::testing;
using Catch::Matchers::ContainsSubstring;

namespace {

std::string Bytes(const void* p, std::size_t n) { return std::string(static_cast<const char*>(p), n); }

// Everything that moves or shows, tick by tick, bit for bit: every entity's pose, its LEDs'
// colours and the controllers' state changes.
std::string Trace(sim::Simulation& s, int ticks) {
  std::string out;
  for (int t = 0; t < ticks && !s.IsFinished(); ++t) {
    s.Step();
    out += "tick " + std::to_string(s.Tick()) + "\n";
    for (const auto& e : s.GetSpace().Entities()) {
      const sim::BodyPart& b = e->body;
      out += e->Id();
      out += Bytes(b.position.data(), 3 * sizeof(double));
      out += Bytes(b.orientation.coeffs().data(), 4 * sizeof(double));
      const double yaw = b.yaw.Value();
      out += Bytes(&yaw, sizeof yaw);
      if (e->leds)
        for (const auto& led : e->leds->leds) out += led.color.ToString();
      out += "\n";
    }
    for (const auto& c : s.StateChanges())
      out += std::to_string(c.robot) + " " + c.change.machine + " " + c.change.from + ">" + c.change.to + " " +
             c.change.label + "\n";
  }
  return out;
}

// The experiment without its outputs (no file is written by the test).
std::string WithoutOutputs(std::string xml) {
  xml = std::regex_replace(xml, std::regex(R"(<visualization>[\s\S]*?</visualization>)"), "");
  return std::regex_replace(xml, std::regex(R"(states_file="[^"]*")"), "");
}

std::unique_ptr<sim::Simulation> LoadFile(const std::string& file, std::uint64_t seed) {
  const std::string path = std::string(SWARMANOID_SOURCE_DIR) + "/experiments/" + file;
  return Load(WithoutOutputs(ReadFile(path)), {.seed = seed}, path);
}

std::size_t HeapInUse() {
#ifdef SWARMANOID_RESET_TEST_ASAN
  return __sanitizer_get_current_allocated_bytes();
#else
  return mallinfo2().uordblks;
#endif
}

}  // namespace

TEST_CASE("reset: Reset(seed) then N ticks is a fresh load with that seed then N ticks", "[reset]") {
  // Foot-bots alone (C++), three engines and three robot types, the phat-bot (behaviour
  // controllers, grippers, loop functions), and Lua controllers.
  const char* files[] = {"diffusion.xml", "heterogeneous.xml", "phatbot_push.xml", "lua_diffusion.xml"};
  for (const char* file : files) {
    DYNAMIC_SECTION(file) {
      constexpr int kTicks = 120;
      const std::string fresh = Trace(*LoadFile(file, 42), kTicks);
      REQUIRE(!fresh.empty());

      auto s = LoadFile(file, 3);
      const std::string seed3 = Trace(*s, 37);
      s->Reset(42);
      CHECK(s->Tick() == 0);
      CHECK(Trace(*s, kTicks) == fresh);
      // Again, from wherever it ended; and back to the first seed.
      s->Reset(42);
      CHECK(Trace(*s, kTicks) == fresh);
      s->Reset(3);
      CHECK(Trace(*s, 37) == seed3);
    }
  }
}

TEST_CASE("reset: distributed entities are drawn again from the new seed", "[reset]") {
  auto s = LoadFile("diffusion.xml", 3);
  const math::Vector3 fb5_seed3 = s->GetSpace().Find("fb5")->body.position;
  const math::Vector3 fb0 = s->GetSpace().Find("fb0")->body.position;  // placed by hand
  s->Run();
  s->Reset(4);
  CHECK(s->GetSpace().Find("fb5")->body.position != fb5_seed3);
  CHECK(s->GetSpace().Find("fb5")->body.position == LoadFile("diffusion.xml", 4)->GetSpace().Find("fb5")->body.position);
  CHECK(s->GetSpace().Find("fb0")->body.position == fb0);
  CHECK(s->Seed() == 4);
  CHECK_FALSE(s->IsFinished());
}

TEST_CASE("reset: a hundred resets in one process leave the heap as it was", "[reset]") {
  auto s = LoadFile("diffusion.xml", 1);
  for (int i = 0; i < 10; ++i) {
    s->Reset(static_cast<std::uint64_t>(i));
    Trace(*s, 5);
  }
  const std::size_t before = HeapInUse();
  for (int i = 0; i < 100; ++i) {
    s->Reset(static_cast<std::uint64_t>(i));
    Trace(*s, 5);
  }
  const std::size_t after = HeapInUse();
  INFO("heap in use before " << before << " B, after 100 resets " << after << " B");
  CHECK(after <= before + 16 * 1024);
}

TEST_CASE("reset: entities selected by region change engine with the seed, as a fresh load", "[reset]") {
  Experiment e;
  e.arena = R"(<distribute>
    <position method="uniform" min="-1.5,-1.5,0" max="1.5,1.5,0"/><orientation method="constant" values="0,0,0"/>
    <entity quantity="12" max_trials="100"><foot-bot id="fb"><controller config="wc"/></foot-bot></entity>
  </distribute>)";
  e.engines = R"(<physics_engines>
    <kinematics2d id="west"><entities type="foot-bot" region_min="-2,-2" region_max="0,2"/></kinematics2d>
    <kinematics2d id="east"><entities type="foot-bot" region_min="0,-2" region_max="2,2"/></kinematics2d>
  </physics_engines>)";
  auto owners = [](const sim::Simulation& s) {
    std::string out;
    for (const auto& entity : s.GetSpace().Entities()) out += entity->Id() + ":" + entity->engine->Id() + " ";
    return out;
  };
  auto s = Load(e.Text(), {.seed = 1});
  const std::string seed1 = owners(*s);
  s->Reset(2);
  const std::string seed2 = owners(*s);
  CHECK(seed2 == owners(*Load(e.Text(), {.seed = 2})));
  CHECK(seed2 != seed1);
  CHECK(Trace(*s, 10) == Trace(*Load(e.Text(), {.seed = 2}), 10));
}

TEST_CASE("reset: a seed that cannot place the distributed entities fails, naming the block", "[reset]") {
  // Two foot-bots in a spot that holds them only for some draws.
  Experiment e;
  e.arena = R"(<distribute>
    <position method="uniform" min="-0.2,-0.2,0" max="0.2,0.2,0"/><orientation method="constant" values="0,0,0"/>
    <entity quantity="2" max_trials="1"><foot-bot id="fb"><controller config="wc"/></foot-bot></entity>
  </distribute>)";
  std::optional<std::uint64_t> good, bad;
  for (std::uint64_t seed = 0; seed < 200 && !(good && bad); ++seed) {
    try {
      Load(e.Text(), {.seed = seed});
      if (!good) good = seed;
    } catch (const InputError&) {
      if (!bad) bad = seed;
    }
  }
  REQUIRE(good);
  REQUIRE(bad);
  auto s = Load(e.Text(), {.seed = *good});
  try {
    s->Reset(*bad);
    FAIL("expected the reset to fail");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), ContainsSubstring("test.xml:11: <distribute>"));
    CHECK_THAT(error.what(), ContainsSubstring("with seed " + std::to_string(*bad) + ", cannot place 'fb"));
  }
  CHECK_THROWS_WITH(s->Step(), ContainsSubstring("after a failed Reset"));
  s->Reset(*good);
  CHECK(Trace(*s, 5) == Trace(*Load(e.Text(), {.seed = *good}), 5));
}

TEST_CASE("reset: a simulation with a plugin given as an object cannot reset, and says which", "[reset]") {
  sim::Simulation s;
  s.Loader().LoadCorePlugins();
  s.SetFramework({.ticks_per_second = 10, .max_ticks = 5, .seed = 1});
  s.SetArena(math::Vector3(3, 3, 1), math::Vector3(0, 0, 0.5));
  s.AddEntity(s.MakeEntity("foot-bot", "fb0"));
  s.AssignEngine(*s.GetSpace().Find("fb0"),
                 s.AddEngine(s.Registry().Create<sim::PhysicsEngine>("physics_engine", "kinematics2d"), "k2d"));
  CHECK_THROWS_WITH(s.Reset(2), ContainsSubstring("before Start"));
  s.Loader().Load("libtest_controllers", SWARMANOID_TEST_PLUGIN_DIR);
  s.AddActuator(*s.GetSpace().Find("fb0"), "differential_steering",
                s.FromRegistry<sim::SimulatedActuator>("actuator", "differential_steering:default"));
  s.HostController(*s.GetSpace().Find("fb0"), s.FromRegistry<CCI_Controller>("controller", "test_wheels_controller"),
                   "controller 'wc'", ConfigNode());
  s.Start();
  CHECK_THROWS_WITH(s.Reset(2), ContainsSubstring("cannot reset: physics engine 'k2d' was given as an object"));
  s.Step();  // untouched by the refusal
  CHECK(s.Tick() == 1);
}

TEST_CASE("reset: the outputs of the run after a reset are those of a fresh run with that seed", "[reset]") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("swarmanoid_reset_" + std::to_string(getpid()));
  fs::remove_all(root);
  const std::string path = std::string(SWARMANOID_SOURCE_DIR) + "/experiments/diffusion.xml";
  const std::string xml = std::regex_replace(ReadFile(path), std::regex(R"(length="60")"), "length=\"3\"");
  auto run_into = [&](const fs::path& dir, std::uint64_t seed) {
    auto s = Load(xml, {.seed = seed, .output_dir = dir.string()}, path);
    s->Run();
    s->Finish();
  };
  run_into(root / "fresh", 4);
  const std::string fresh = ReadFile((root / "fresh" / "poses.csv").string());
  REQUIRE(fresh.find("\n30,") != std::string::npos);

  // Cut short by the reset: that run's output is kept as .partial; the next one's replaces it.
  auto s = Load(xml, {.seed = 9, .output_dir = (root / "reset").string()}, path);
  for (int i = 0; i < 12; ++i) s->Step();
  s->Reset(4);
  CHECK(fs::exists(root / "reset" / "poses.csv.partial"));
  CHECK_FALSE(fs::exists(root / "reset" / "poses.csv"));
  s->Run();
  s->Finish();
  CHECK(ReadFile((root / "reset" / "poses.csv").string()) == fresh);
  // Once more from the end of a run.
  s->Reset(4);
  s->Run();
  s->Finish();
  CHECK(ReadFile((root / "reset" / "poses.csv").string()) == fresh);
  fs::remove_all(root);
}
