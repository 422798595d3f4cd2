#include "common/control_interface/controller_host.h"

#include <exception>

#include "common/logging/log.h"
#include "common/logging/log_step_prefix.h"
#include "common/utility/errors.h"

namespace swarmanoid {

ControllerHost::ControllerHost(std::unique_ptr<CCI_Controller> controller, std::string robot_id, std::string label)
    : controller_(std::move(controller)), robot_id_(std::move(robot_id)), label_(std::move(label)) {
  if (!controller_) throw LogicError("ControllerHost: no controller for robot " + robot_id_);
}

ControllerHost::~ControllerHost() = default;

void ControllerHost::AddSensor(const std::string& name, CCI_Sensor& sensor) {
  if (wired_) throw LogicError("ControllerHost::AddSensor after Wire (robot " + robot_id_ + ")");
  sensors_.emplace_back(name, &sensor);
}

void ControllerHost::AddActuator(const std::string& name, CCI_Actuator& actuator) {
  if (wired_) throw LogicError("ControllerHost::AddActuator after Wire (robot " + robot_id_ + ")");
  actuators_.emplace_back(name, &actuator);
}

void ControllerHost::Wire() {
  if (wired_) throw LogicError("ControllerHost::Wire twice (robot " + robot_id_ + ")");
  CCI_Controller::Wiring wiring;
  wiring.id = robot_id_;
  for (const auto& [name, sensor] : sensors_) wiring.sensors[name] = sensor;
  for (const auto& [name, actuator] : actuators_) wiring.actuators[name] = actuator;
  wiring.random = random_;
  wiring.plugins = plugins_;
  controller_->Wire(std::move(wiring));
  wired_ = true;
}

void ControllerHost::Init(const ConfigNode& element, std::uint64_t tick) {
  if (!wired_) Wire();
  controller_->SetTick(tick);
  const ConfigNode params = element.Valid() ? element.Child("params").value_or(ConfigNode()) : ConfigNode();
  // The log names the robot during Init; the caller's prefix comes back afterwards.
  const std::string prefix = Log::ThreadPrefix();
  struct RestorePrefix {
    const std::string& prefix;
    ~RestorePrefix() { Log::SetThreadPrefix(prefix); }
  } restore{prefix};
  Log::SetThreadPrefix(robot_id_);
  // The controller's own element is readable during Init only (it points into the document).
  controller_->SetControllerElement(element);
  struct ForgetElement {
    CCI_Controller& c;
    ~ForgetElement() { c.SetControllerElement(ConfigNode()); }
  } forget{*controller_};
  std::string failure;
  try {
    controller_->Init(params);
    return;
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    failure = "robot '" + robot_id_ + "': the controller's Init failed: " + e.what();
  }
  if (element.Valid()) element.Fail(failure);
  throw InputError(failure);
}

void ControllerHost::Step(std::uint64_t tick) {
  // The log names the robot during its step too (the browser viewer shows each robot's lines),
  // by pointer: copying strings here cost about a tenth of a foot-bot's robot-step.
  struct RestorePrefix {
    const std::string* previous;
    ~RestorePrefix() { log_detail::SwapStepPrefix(previous); }
  } restore{log_detail::SwapStepPrefix(&robot_id_)};
  try {
    controller_->SetTick(tick);
    controller_->ControlStep();
  } catch (...) {
    RethrowWithContext("tick " + std::to_string(tick) + ", robot " + robot_id_ + " (" + label_ + "), control step");
  }
}

}  // namespace swarmanoid
