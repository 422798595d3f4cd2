#include "common/control_interface/ci_controller.h"

namespace swarmanoid {

CCI_Controller::~CCI_Controller() = default;

void CCI_Controller::Wire(Wiring wiring) {
  id_ = std::move(wiring.id);
  sensors_ = std::move(wiring.sensors);
  actuators_ = std::move(wiring.actuators);
  random_ = wiring.random;
  plugins_ = wiring.plugins;
}

const PluginRegistry& CCI_Controller::Plugins() const {
  if (!plugins_)
    throw InputError("robot " + id_ + ": the controller looks plugins up by name, but its host gave it no plugin "
                     "registry");
  return *plugins_;
}

void CCI_Controller::ThrowMissing(const char* what, const std::string& name,
                                  const char* section) const {
  std::string known;
  if (std::string(what) == "sensor")
    for (const auto& [n, s] : sensors_) known += " " + n;
  else
    for (const auto& [n, a] : actuators_) known += " " + n;
  throw InputError("robot " + id_ + ": the controller asks for the " + what + " '" + name +
                   "', which is not configured in the controller's " + section +
                   (known.empty() ? std::string(" (none are)") : "; configured:" + known));
}

void CCI_Controller::ThrowWrongType(const char* what, const std::string& name) const {
  throw InputError("robot " + id_ + ": the " + what + " '" + name +
                   "' is not of the type the controller asks for");
}

}  // namespace swarmanoid
