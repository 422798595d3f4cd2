#pragma once
// CCI_Controller: the base of every robot controller. The same controller source runs in the
// simulator (hosted by the core) and on the robot (hosted by real_robot/): it sees only this
// interface, its sensors and actuators by name, its random stream and its parameters.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "common/control_interface/ci_sensor.h"
#include "common/plugin/plugin.h"
#include "common/utility/random.h"

namespace swarmanoid {

class CCI_Controller : public Plugin {
 public:
  ~CCI_Controller() override;

  // `params` is the controller's <params> element (Valid() is false when it has none).
  virtual void Init(const ConfigNode& params) = 0;
  virtual void ControlStep() = 0;
  virtual void Reset() {}
  virtual void Destroy() {}

  // The device named as in the XML (<footbot_proximity .../> -> "footbot_proximity").
  // InputError naming the device when the controller's XML did not configure it, or when it is
  // not of type T.
  template <typename T>
  T& GetSensor(const std::string& name) const {
    return Lookup<T>(sensors_, name, "sensor", "<sensors>");
  }
  template <typename T>
  T& GetActuator(const std::string& name) const {
    return Lookup<T>(actuators_, name, "actuator", "<actuators>");
  }
  bool HasSensor(const std::string& name) const { return sensors_.count(name) != 0; }
  bool HasActuator(const std::string& name) const { return actuators_.count(name) != 0; }

  // The robot's id ("fb3").
  const std::string& Id() const { return id_; }
  // This robot's controller stream, derived from (experiment seed, "<id>/controller").
  RandomStream& Random() { return random_; }
  // Ticks since the start of the experiment (0 during Init, 1 in the first ControlStep).
  std::uint64_t Tick() const { return tick_; }
  // The host's plugin registry: behaviors and utilities by name (CCI_BehaviorController's
  // root_behavior, the Lua toolkit). InputError naming the robot when the host gave none (a
  // controller wired by hand).
  const PluginRegistry& Plugins() const;
  bool HasPlugins() const { return plugins_ != nullptr; }

  // A change of a finite state machine's state, recorded for the text output.
  struct StateChange {
    std::uint64_t tick;
    std::string machine, from, to, label;
  };
  // Controllers built from state machines append here; the host drains it after each tick.
  std::vector<StateChange>& StateChanges() { return state_changes_; }
  // The state each of its state machines is in now, appended to `out`: what a viewer shows of a
  // robot before its first transition (the browser viewer's FSM colours and population plot).
  // Behavior controllers report their behaviors' machines; the default reports none, and the
  // robot's state is then known from its first transition on.
  struct MachineState {
    std::string machine, state;
  };
  virtual void CurrentStates(std::vector<MachineState>& out) const { (void)out; }

  // For hosts (ControllerHost, in the simulator and the robot runtime): wire the controller to
  // its robot.
  struct Wiring {
    std::string id;
    std::map<std::string, CCI_Sensor*> sensors;
    std::map<std::string, CCI_Actuator*> actuators;
    RandomStream random;
    const PluginRegistry* plugins = nullptr;  // the host's; outlives the controller
  };
  void Wire(Wiring wiring);
  void SetTick(std::uint64_t tick) { tick_ = tick; }
  // The controller's own XML element (<lua_controller id="lc" script="...">), for controllers
  // that declare attributes on it (the loader allows only those). Set by the simulator around
  // Init, and valid only then (it points into the experiment document); invalid elsewhere.
  void SetControllerElement(ConfigNode element) { element_ = std::move(element); }
  const ConfigNode& ControllerElement() const { return element_; }

 private:
  template <typename T, typename Base>
  T& Lookup(const std::map<std::string, Base*>& devices, const std::string& name,
            const char* what, const char* section) const {
    auto it = devices.find(name);
    if (it == devices.end()) ThrowMissing(what, name, section);
    T* typed = dynamic_cast<T*>(it->second);
    if (!typed) ThrowWrongType(what, name);
    return *typed;
  }
  [[noreturn]] void ThrowMissing(const char* what, const std::string& name, const char* section) const;
  [[noreturn]] void ThrowWrongType(const char* what, const std::string& name) const;

  std::string id_;
  std::map<std::string, CCI_Sensor*> sensors_;
  std::map<std::string, CCI_Actuator*> actuators_;
  RandomStream random_;
  const PluginRegistry* plugins_ = nullptr;
  std::uint64_t tick_ = 0;
  std::vector<StateChange> state_changes_;
  ConfigNode element_;
};

}  // namespace swarmanoid

// SWARMANOID_REGISTER_CONTROLLER(Class, {.name = "xml_label", .short_description = ..., ...})
#define SWARMANOID_REGISTER_CONTROLLER(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("controller", ::swarmanoid::CCI_Controller, CLASS, __VA_ARGS__)
