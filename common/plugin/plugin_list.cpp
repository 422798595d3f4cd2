// Compiled into every library that registers plugins with the SWARMANOID_REGISTER_* macros (the
// plugin modules, the core library for its own entity types and media, statically linked
// executables): that library's private list of registrations.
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
