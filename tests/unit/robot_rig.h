#pragma once
// Hand-made robots for unit tests, no simulator, derived from each robot's device table
// (common/control_interface/device_table.h): a rig holds every device of the table, each under
// its name in code (the table's last column) — sensors as OpenSensor<interface>, whose
// readings a test sets; actuators as their CCI classes, whose commands a test reads — and wires
// them into a controller the way a host would, minus those named in `without`. A test sets
// readings, calls state.ReadState(), steps behaviors, calls state.ApplyState() and checks what
// the actuators were told.
#include <cstdint>
#include <set>
#include <string>
#include <utility>

#include "common/control_interface/ci_controller.h"

#define SWARMANOID_RIG_SENSOR_MEMBER_(id, name, type, member) ::swarmanoid::OpenSensor<type> member;
#define SWARMANOID_RIG_ACTUATOR_MEMBER_(id, name, type, member) type member;
#define SWARMANOID_RIG_WIRE_SENSOR_(id, name, type, member) \
  if (!without.count(name)) wiring.sensors[name] = &member;
#define SWARMANOID_RIG_WIRE_ACTUATOR_(id, name, type, member) \
  if (!without.count(name)) wiring.actuators[name] = &member;

// The devices of a robot whose table is LIST, as members, and WireDevices(), which puts them in
// a controller's wiring.
#define SWARMANOID_RIG_DEVICES(LIST)                                                                 \
  LIST(SWARMANOID_RIG_SENSOR_MEMBER_, SWARMANOID_RIG_ACTUATOR_MEMBER_)                               \
  void WireDevices(::swarmanoid::CCI_Controller::Wiring& wiring, const std::set<std::string>& without) { \
    LIST(SWARMANOID_RIG_WIRE_SENSOR_, SWARMANOID_RIG_WIRE_ACTUATOR_)                                 \
  }

namespace swarmanoid::testing {

// A controller that does nothing itself: states are built from it.
class TestController : public CCI_Controller {
 public:
  void Init(const ConfigNode&) override {}
  void ControlStep() override {}
};

// What every rig shares: its controller, its id and seed, the devices left out. `Derived`
// holds the devices (SWARMANOID_RIG_DEVICES) and, for MakeState, names its robot state.
template <typename Derived, typename State>
class RobotRig {
 public:
  RobotRig(std::string id, std::set<std::string> without, std::uint64_t seed)
      : id_(std::move(id)), without_(std::move(without)), seed_(seed) {}

  // Wires these devices into any controller (a behavior controller under test, say).
  void WireInto(CCI_Controller& c) {
    CCI_Controller::Wiring w;
    w.id = id_;
    w.random = RandomStream(seed_, id_ + "/controller");
    w.plugins = plugins;
    static_cast<Derived&>(*this).WireDevices(w, without_);
    c.Wire(std::move(w));
  }
  State MakeState() { return State(controller); }

  // The registry behavior controllers find behaviors in (null: none), for WireInto.
  const PluginRegistry* plugins = nullptr;
  TestController controller;

 private:
  std::string id_;
  std::set<std::string> without_;
  std::uint64_t seed_;
};

}  // namespace swarmanoid::testing
