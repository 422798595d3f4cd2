// The repository's behaviors and utilities by name: its registrations (behaviors_plugin.cpp,
// compiled into this test as into a robot executable), driven through a behavior controller and
// the XML.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/behavioral_toolkit/ci_behavior_registry.h"
#include "common/behavioral_toolkit/ci_utility.h"
#include "common/configuration/config_node.h"
#include "unit/footbot_rig.h"
#include "unit/repository_plugins.h"

using namespace swarmanoid;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;

namespace {

class RepositoryController : public CCI_BehaviorController<CCI_FootBotState> {};

const PluginRegistry& Repository() { return testing::RepositoryPlugins(); }

}  // namespace

TEST_CASE("repository: every behavior is registered and declares prefixed parameters", "[repository]") {
  const BehaviorRegistry<CCI_FootBotState> foot(Repository());
  CHECK(foot.Names() == std::vector<std::string>{"assemble", "assemble_and_move", "follow_led_chain",
                                                 "go_to_led", "go_to_light", "obstacle_avoidance",
                                                 "phatbot_follow_chain", "pull", "push", "random_walk",
                                                 "random_walk_avoidance"});
  CHECK(Repository().Names("behavior", "CCI_HandBotState") ==
        std::vector<std::string>{"handbot_push_cue", "handbot_slots"});
  for (const auto& name : foot.Names()) {
    auto behavior = foot.Create(name);
    CHECK(behavior->Name() == name);
    // The record declares what the behavior reads, each with a type and a line of doc.
    const auto& declared = foot.Find(name)->info.parameters;
    CHECK(declared.size() == behavior->Parameters().size());
    for (const auto& spec : declared) {
      CHECK_FALSE(spec.name.empty());
      CHECK_FALSE(spec.type.empty());
      CHECK_FALSE(spec.doc.empty());
    }
    CHECK_FALSE(foot.Find(name)->info.short_description.empty());
  }
  CHECK(Repository().Find("behavior", "push", "CCI_FootBotState")->info.parameters.front().name.rfind("phatbot_", 0) == 0);
}

TEST_CASE("repository: root_behavior picks a behavior; its parameters come from <params>",
          "[repository]") {
  testing::FootBotRig rig;
  rig.plugins = &Repository();
  RepositoryController controller;
  rig.WireInto(controller);
  auto doc = ConfigDocument::Parse(
      "<controller>\n  <params root_behavior=\"obstacle_avoidance\"\n"
      "          obstacle_avoidance_method=\"dummy\" obstacle_avoidance_speed=\"3\"/>\n</controller>",
      "repo.argos");
  controller.Init(doc.Root().RequiredChild("params"));
  rig.SetOnlyProximity(1, 0.9);
  controller.ControlStep();
  CHECK(rig.wheels.LeftVelocity() == 3);
  CHECK(rig.wheels.RightVelocity() == -3);
  rig.SetOnlyProximity(1, 0.0);
  controller.ControlStep();
  CHECK(rig.wheels.LeftVelocity() == 0);  // nothing written: the wheels stop

  RepositoryController typo;
  rig.WireInto(typo);
  auto bad = ConfigDocument::Parse(
      "<controller>\n  <params root_behavior=\"random_walk_avoidance\" random_walk_max_sped=\"3\"/>\n</controller>",
      "repo.argos");
  CHECK_THROWS_WITH(typo.Init(bad.Root().RequiredChild("params")),
                    Equals("repo.argos:2: <params> attribute 'random_walk_max_sped': unknown attribute; "
                           "did you mean 'random_walk_max_speed'?"));

  RepositoryController unknown;
  rig.WireInto(unknown);
  auto misspelt = ConfigDocument::Parse("<controller>\n  <params root_behavior=\"go_to_ligth\"/>\n</controller>", "repo.argos");
  CHECK_THROWS_WITH(unknown.Init(misspelt.Root().RequiredChild("params")),
                    Catch::Matchers::StartsWith("repo.argos:2: <params> attribute 'root_behavior': unknown behavior "
                                                "'go_to_ligth'; did you mean 'go_to_light'?"));
  // A hand-bot behavior is not a foot-bot's.
  RepositoryController other_robot;
  rig.WireInto(other_robot);
  auto hand = ConfigDocument::Parse("<controller>\n  <params root_behavior=\"handbot_slots\"/>\n</controller>", "repo.argos");
  CHECK_THROWS_WITH(other_robot.Init(hand.Root().RequiredChild("params")),
                    Catch::Matchers::ContainsSubstring("unknown behavior 'handbot_slots'"));
}

TEST_CASE("repository: behaviors report what they saw", "[repository]") {
  testing::FootBotRig rig;
  rig.plugins = &Repository();
  RepositoryController controller;
  rig.WireInto(controller);
  auto doc = ConfigDocument::Parse("<c><params root_behavior=\"obstacle_avoidance\" obstacle_avoidance_method=\"dummy\"/></c>",
                                   "repo.argos");
  controller.Init(doc.Root().RequiredChild("params"));
  rig.SetOnlyProximity(1, 0.9);
  controller.ControlStep();
  BehaviorReport report;
  controller.Root().Report(report);
  REQUIRE(report.values.size() == 2);
  CHECK(report.values[0].first == "obstacle_seen");
  CHECK(std::get<bool>(report.values[0].second));
  CHECK(report.values[1].first == "obstacle_angle");
  CHECK(std::get<double>(report.values[1].second) > 0);  // sensor 1 is on the left
}

TEST_CASE("repository: utilities by name", "[repository]") {
  const PluginRegistry& r = Repository();
  CHECK(r.Names("utility") ==
        std::vector<std::string>{"filter_vector", "proximity_angle", "wheels_from_direction", "wheels_from_vector"});
  auto wheels = r.Create<CCI_Utility>("utility", "wheels_from_vector");
  CHECK(wheels->Methods().empty());  // a function
  // Straight ahead at 5 cm/s, then a target at 90 degrees: turn in place.
  auto straight = wheels->Call({5.0, 0.0, 10.0, std::string("no_reverse")});
  CHECK(std::get<double>(straight[0]) == 5.0);
  CHECK(std::get<double>(straight[1]) == 5.0);
  auto turn = wheels->Call({0.0, 5.0, 10.0, std::string("no_reverse")});
  CHECK(std::get<double>(turn[0]) == -5.0);
  CHECK(std::get<double>(turn[1]) == 5.0);
  CHECK_THROWS_WITH(wheels->Call({0.0, 5.0, 10.0, std::string("backwards")}),
                    Equals("mode: expected \"no_reverse\", \"with_reverse\" or \"reverse_only\", found \"backwards\""));

  auto angle = r.Create<CCI_Utility>("utility", "proximity_angle");
  CHECK_THAT(std::get<double>(angle->Call({std::int64_t{0}, std::int64_t{4}})[0]), WithinAbs(M_PI / 4, 1e-12));
  CHECK_THROWS_WITH(angle->Call({std::int64_t{4}, std::int64_t{4}}), Equals("index: the ring has 4 sensors"));

  // An object: made by Call, then its methods; it says what it holds.
  auto filter = r.Create<CCI_Utility>("utility", "filter_vector");
  CHECK(filter->Call({0.5, std::int64_t{2}}).empty());
  CHECK(filter->Methods().size() == 4);
  auto v = filter->CallMethod("filter", {4.0, 2.0});  // 0.5 (4, 2) + 0.5 / 2 (0 + 0)
  CHECK(std::get<double>(v[0]) == 2.0);
  CHECK(std::get<double>(v[1]) == 1.0);
  const std::size_t small = filter->Footprint();
  filter->CallMethod("set_window", {std::int64_t{100}});
  CHECK(filter->Footprint() > small);
  CHECK_THROWS_WITH(filter->CallMethod("set_window", {std::int64_t{0}}),
                    Equals("window: expected 1 to 100000 ticks, found 0"));
}
