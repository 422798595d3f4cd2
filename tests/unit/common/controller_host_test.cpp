// ControllerHost: what the simulator and the robot runtime both do to run a controller.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <memory>
#include <stdexcept>
#include <string>

#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/controller_host.h"
#include "common/logging/log.h"

using namespace swarmanoid;
using Catch::Matchers::Equals;

namespace {

// Records what it was given; fails in Init or ControlStep on request (<params fail="...">).
class Probe : public CCI_Controller {
 public:
  void Init(const ConfigNode& params) override {
    prefix_in_init = Log::ThreadPrefix();
    element_in_init = ControllerElement().Valid() ? ControllerElement().Name() : "";
    tick_in_init = Tick();
    first_draw = Random().Uniform01();
    has_wheels = HasActuator("differential_steering");
    plugins = HasPlugins() ? &Plugins() : nullptr;
    const std::string fail = params.Get<std::string>("fail", "");
    if (fail == "config") params.Fail("a bad value", "fail");
    if (fail == "runtime") throw std::runtime_error("cannot start");
    step_fails = params.Get<bool>("step_fails", false);
  }
  void ControlStep() override {
    last_tick = Tick();
    if (step_fails) throw InputError("wheels jammed");
    if (Tick() == 99) throw LogicError("our bug");
  }
  std::string prefix_in_init, element_in_init;
  std::uint64_t tick_in_init = 0, last_tick = 0;
  double first_draw = 0;
  bool has_wheels = false, step_fails = false;
  const PluginRegistry* plugins = nullptr;
};

// Asks for the registry its host did not give.
class NeedsPlugins : public CCI_Controller {
 public:
  void Init(const ConfigNode&) override { Plugins(); }
  void ControlStep() override {}
};

ConfigDocument Element(const std::string& params) {
  return ConfigDocument::Parse("<probe_controller id=\"c\">\n  <params " + params + "/>\n</probe_controller>", "ctrl.xml");
}

}  // namespace

TEST_CASE("controller host: wires devices, stream and registry, then Init with the tick and the element",
          "[controller_host]") {
  CCI_DifferentialSteeringActuator wheels;
  PluginRegistry registry;
  auto owned = std::make_unique<Probe>();
  Probe& probe = *owned;
  ControllerHost host(std::move(owned), "r1", "controller 'c'");
  host.AddActuator("differential_steering", wheels);
  host.SetRandom(RandomStream(5, "r1/controller"));
  host.SetPlugins(&registry);
  Log::SetThreadPrefix("runtime");
  auto doc = Element("");
  host.Init(doc.Root(), 3);
  CHECK(probe.has_wheels);
  CHECK(&probe.GetActuator<CCI_DifferentialSteeringActuator>("differential_steering") == &wheels);
  CHECK(probe.plugins == &registry);
  CHECK(probe.first_draw == RandomStream(5, "r1/controller").Uniform01());
  CHECK(probe.tick_in_init == 3);
  CHECK(probe.prefix_in_init == "r1");        // the log names the robot during Init
  CHECK(Log::ThreadPrefix() == "runtime");   // and the caller's prefix comes back
  CHECK(probe.element_in_init == "probe_controller");
  CHECK_FALSE(probe.ControllerElement().Valid());  // readable during Init only
  CHECK(host.Actuators().size() == 1);
  Log::SetThreadPrefix("");

  host.Step(4);
  CHECK(probe.last_tick == 4);
  CHECK_THROWS_AS(host.AddActuator("late", wheels), LogicError);  // the devices are wired once
}

TEST_CASE("controller host: Init errors name the element and the robot", "[controller_host]") {
  {
    ControllerHost host(std::make_unique<Probe>(), "r1", "controller 'c'");
    auto doc = Element("fail=\"runtime\"");
    CHECK_THROWS_WITH(host.Init(doc.Root()),
                      Equals("ctrl.xml:1: <probe_controller>: robot 'r1': the controller's Init failed: cannot start"));
  }
  {
    // A ConfigError of the controller's own passes unchanged.
    ControllerHost host(std::make_unique<Probe>(), "r1", "controller 'c'");
    auto doc = Element("fail=\"config\"");
    CHECK_THROWS_WITH(host.Init(doc.Root()), Equals("ctrl.xml:2: <params> attribute 'fail': a bad value"));
  }
  {
    // Without an element (a controller built in code): an InputError with the same text.
    ControllerHost host(std::make_unique<NeedsPlugins>(), "r1", "controller 'c'");
    try {
      host.Init(ConfigNode());
      FAIL("expected an error");
    } catch (const ConfigError&) {
      FAIL("no element: no ConfigError");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Equals("robot 'r1': the controller's Init failed: robot r1: the controller looks plugins up "
                                  "by name, but its host gave it no plugin registry"));
    }
  }
}

TEST_CASE("controller host: step errors carry the tick, the robot and the controller, keeping their kind",
          "[controller_host]") {
  ControllerHost host(std::make_unique<Probe>(), "fb3", "controller <probe_controller>");
  auto doc = Element("step_fails=\"true\"");
  host.Init(doc.Root());
  try {
    host.Step(7);
    FAIL("expected an error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Equals("tick 7, robot fb3 (controller <probe_controller>), control step: wheels jammed"));
  }
  ControllerHost ours(std::make_unique<Probe>(), "fb3", "controller 'c'");
  auto plain = Element("");
  ours.Init(plain.Root());
  CHECK_THROWS_AS(ours.Step(99), LogicError);
}
