// One way to register anything, end to end: a medium that only a plugin provides, loaded by
// name from <media>; behaviors found by name in the registry from an experiment file (the
// behavior repository is a plugin library); what `swarmanoid query` lists of the new kinds.
#include <regex>

#include "integration/harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

// Every log line written while it lives.
class LogLines {
 public:
  LogLines() {
    Log::SetSink([this](LogLevel, const std::string& line) { lines_ += line + "\n"; });
  }
  ~LogLines() { Log::SetSink({}); }
  const std::string& Text() const { return lines_; }

 private:
  std::string lines_;
};

constexpr const char* kDiffusionBt = R"(<controllers>
  <footbot_diffusion_bt_controller id="bt" library="libfootbot_diffusion_bt">
    <actuators><differential_steering/></actuators><sensors><footbot_proximity/></sensors>
    <params PARAMS/>
  </footbot_diffusion_bt_controller>
</controllers>)";

Experiment DiffusionBt(const std::string& params) {
  Experiment e;
  e.controllers = std::regex_replace(std::string(kDiffusionBt), std::regex("PARAMS"), params);
  e.arena = R"(<foot-bot id="fb0"><body position="0,0,0"/><controller config="bt"/></foot-bot>)";
  return e;
}

}  // namespace

TEST_CASE("a medium only a plugin provides is loaded by its name from <media>") {
  LogLines log;
  Experiment e;
  e.extra = R"(<media><test_tally id="t" every="2"/><led id="leds"/></media>)";
  auto s = Load(e.Text());
  REQUIRE(s->FindMedium("t") != nullptr);
  CHECK(std::string(s->FindMedium("t")->Kind()) == "test_tally");
  s->Step();  // updates: 1 at the start, 2 after the first tick
  CHECK_THAT(log.Text(), ContainsSubstring("test_tally t: update 2"));
  CHECK_THAT(s->Registry().Find("medium", "test_tally")->info.library, ContainsSubstring("libswarmanoid_test_medium.so"));

  // Its declared parameters are checked like anyone's; an unknown medium is a near miss.
  e.extra = R"(<media><test_tally id="t" evry="2"/></media>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:14: <test_tally> attribute 'evry': unknown attribute; "
                                                    "did you mean 'every'?"));
  e.extra = R"(<media><test_taly id="t"/></media>)";
  CHECK_THAT(LoadError(e.Text()), ContainsSubstring("test.xml:14: <test_taly>: unknown element <test_taly> inside "
                                                    "<media>; did you mean <test_tally>?"));
}

TEST_CASE("behaviors come from the registry: root_behavior, their parameters, near misses") {
  // A registered behavior as the root, its parameters from <params>.
  auto s = Load(DiffusionBt(R"(root_behavior="obstacle_avoidance" obstacle_avoidance_method="dummy")").Text());
  s->Step();
  // An unknown behavior, and an unknown parameter of a known one: file, line, element, near miss.
  CHECK_THAT(LoadError(DiffusionBt(R"(root_behavior="random_wlak")").Text()),
             ContainsSubstring("test.xml:6: <params> attribute 'root_behavior': unknown behavior 'random_wlak'; did you "
                               "mean 'random_walk'?"));
  CHECK_THAT(LoadError(DiffusionBt(R"(random_walk_max_sped="3")").Text()),
             ContainsSubstring("test.xml:6: <params> attribute 'random_walk_max_sped': unknown attribute; did you mean "
                               "'random_walk_max_speed'?"));
  // The repository's behaviors are those of its library, recorded with their parameters.
  const auto* entry = s->Registry().Find("behavior", "random_walk", "CCI_FootBotState");
  REQUIRE(entry != nullptr);
  CHECK_THAT(entry->info.library, ContainsSubstring("libswarmanoid_behaviors.so"));
  CHECK(entry->info.parameters.size() == 7);
  CHECK(s->Registry().Find("behavior", "lua_behavior", "CCI_FootBotState") != nullptr);
}

TEST_CASE("query lists media, behaviors with their robot state, and utilities") {
  std::string output;
  REQUIRE(RunCli("query medium", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("led") && ContainsSubstring("range_and_bearing") && ContainsSubstring("library: <core>"));
  REQUIRE(RunCli("query behavior", &output) == 0);
  for (const char* name : {"random_walk (CCI_FootBotState)", "assemble_and_move (CCI_FootBotState)",
                           "handbot_slots (CCI_HandBotState)", "lua_behavior (CCI_FootBotState)", "random_walk_min_speed"})
    CHECK_THAT(output, ContainsSubstring(name));
  REQUIRE(RunCli("query utility", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("filter_vector") && ContainsSubstring("wheels_from_vector"));
  REQUIRE(RunCli("query go_to_led", &output) == 0);
  CHECK_THAT(output, ContainsSubstring("go_to_led_color"));
}
