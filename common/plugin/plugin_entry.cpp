// Compiled into every plugin library (and into statically linked executables): the library's
// private list of registrations and its extern "C" entry points.
#include "common/plugin/plugin.h"

namespace swarmanoid::detail {

std::vector<Registration>& LocalRegistrations() {
  static std::vector<Registration> registrations;
  return registrations;
}

void RegisterLocalPlugins(PluginRegistrar& registrar) {
  for (Registration r : LocalRegistrations()) r(registrar);
}

}  // namespace swarmanoid::detail

extern "C" __attribute__((visibility("default"))) int swarmanoid_plugin_abi_version() {
  return swarmanoid::kPluginAbiVersion;
}

extern "C" __attribute__((visibility("default"))) void swarmanoid_plugin_register(
    swarmanoid::PluginRegistrar* registrar) {
  swarmanoid::detail::RegisterLocalPlugins(*registrar);
}
