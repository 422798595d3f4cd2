#pragma once
// ControllerHost: how a controller is run, the same in the simulator (one host per robot,
// sim::Simulation) and on the robot (real_robot/runtime): its devices are wired by name, its
// tick is set before every call, and its errors say which robot and which controller.
//
//   host.AddSensor("footbot_proximity", proximity);   ... every device, in the XML's order
//   host.SetRandom(RandomStream(seed, id + "/controller"));
//   host.Init(controller_element);                    Wire, tick, Init(<params>)
//   host.Step(tick);                                  every tick: SetTick, ControlStep
//
// A controller sees only what CCI_Controller::Wiring gives it: nothing here depends on where it
// runs.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/configuration/config_node.h"
#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_sensor.h"
#include "common/plugin/plugin.h"
#include "common/utility/random.h"

namespace swarmanoid {

class ControllerHost {
 public:
  // Hosts `controller` for the robot `robot_id`. `label` names the controller in errors:
  // "controller 'fdc'" (the simulator: the <controllers> entry), "controller
  // <footbot_diffusion_controller>" (the robot: its type).
  ControllerHost(std::unique_ptr<CCI_Controller> controller, std::string robot_id, std::string label);
  ~ControllerHost();
  ControllerHost(const ControllerHost&) = delete;
  ControllerHost& operator=(const ControllerHost&) = delete;

  // --- Before Init. ---
  // The device the controller asks for by `name` (its element name in the XML); devices are
  // kept in the order they are added.
  void AddSensor(const std::string& name, CCI_Sensor& sensor);
  void AddActuator(const std::string& name, CCI_Actuator& actuator);
  // The controller's random stream (the simulator and the robot derive it from the experiment
  // seed and "<robot id>/controller", so that both draw the same numbers).
  void SetRandom(RandomStream random) { random_ = random; }
  // The host's plugin registry, where behavior controllers find behaviors and utilities by name
  // (CCI_Controller::Plugins). Must outlive the host.
  void SetPlugins(const PluginRegistry* plugins) { plugins_ = plugins; }

  // Hands the devices, the stream and the registry to the controller (Init does it when not
  // done yet). Once only.
  void Wire();
  // Wires, sets the tick and runs the controller's Init with the <params> child of `element`
  // (the controller's XML element, which the controller may read during Init only; invalid:
  // no parameters). The log is prefixed by the robot's id meanwhile. A ConfigError passes
  // unchanged; any other error becomes one on `element`: "robot 'fb3': the controller's Init
  // failed: ..." (an InputError with the same text when `element` is invalid).
  void Init(const ConfigNode& element, std::uint64_t tick = 0);
  // One control step of tick `tick` (ticks since the start). Errors are rethrown (same kind)
  // as "tick 5, robot fb3 (controller 'fdc'), control step: ...".
  void Step(std::uint64_t tick);
  // The end of the run.
  void Destroy() { controller_->Destroy(); }

  CCI_Controller& Controller() const { return *controller_; }
  const std::string& RobotId() const { return robot_id_; }
  const std::string& Label() const { return label_; }
  // The devices as added (name, device).
  const std::vector<std::pair<std::string, CCI_Sensor*>>& Sensors() const { return sensors_; }
  const std::vector<std::pair<std::string, CCI_Actuator*>>& Actuators() const { return actuators_; }

 private:
  std::unique_ptr<CCI_Controller> controller_;
  std::string robot_id_;
  std::string label_;
  std::vector<std::pair<std::string, CCI_Sensor*>> sensors_;
  std::vector<std::pair<std::string, CCI_Actuator*>> actuators_;
  RandomStream random_;
  const PluginRegistry* plugins_ = nullptr;
  bool wired_ = false;
};

}  // namespace swarmanoid
