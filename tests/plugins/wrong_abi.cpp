// A library that claims another plugin ABI version.
#include "common/plugin/plugin.h"
extern "C" __attribute__((visibility("default"))) int swarmanoid_plugin_abi_version() { return 999; }
extern "C" __attribute__((visibility("default"))) void swarmanoid_plugin_register(swarmanoid::PluginRegistrar*) {}
