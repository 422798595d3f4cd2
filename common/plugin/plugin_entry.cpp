// Compiled into every plugin library (and into statically linked executables), with
// plugin_list.cpp: the library's extern "C" entry points, which hand its registrations to the
// registry the loader gives.
#include "common/plugin/plugin.h"

extern "C" __attribute__((visibility("default"))) int swarmanoid_plugin_abi_version() {
  return swarmanoid::kPluginAbiVersion;
}

extern "C" __attribute__((visibility("default"))) void swarmanoid_plugin_register(
    swarmanoid::PluginRegistrar* registrar) {
  swarmanoid::detail::RegisterLocalPlugins(*registrar);
}
