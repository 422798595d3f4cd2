#pragma once
// How a library built against these headers registers its ARGoS3 classes with swarmanoid.
//
// REGISTER_CONTROLLER and REGISTER_LOOP_FUNCTIONS add an entry to the library's own list
// (hidden: every shared library has its own). The library's entry points, which swarmanoid's
// plugin loader looks up after dlopen, are defined here as inline functions with C linkage:
// any number of translation units may include this header, the linker keeps one copy per
// library, and no build-system help is needed. swarmanoid then registers each entry as a
// plugin of its kind (controller, loop functions) under the ARGoS3 label, hosted by the layer.
#include <cstddef>
#include <vector>

#include <argos3/core/config.h>

namespace swarmanoid {
class PluginRegistrar;
}

#define ARGOS_COMPAT_CONCAT_(a, b) a##b
#define ARGOS_COMPAT_CONCAT(a, b) ARGOS_COMPAT_CONCAT_(a, b)

namespace argos::compat {

enum class EPluginKind { CONTROLLER, LOOP_FUNCTIONS };

struct SRegistration {
  EPluginKind Kind;
  const char* Label;      // the XML name
  const char* ClassName;  // for messages
  void* (*Maker)();       // a new instance (a CCI_Controller* or a CLoopFunctions*)
};

__attribute__((visibility("hidden"))) inline std::vector<SRegistration>& LocalRegistrations() {
  static std::vector<SRegistration> registrations;
  return registrations;
}

// Implemented by libargos3core_simulator: registers a library's entries into swarmanoid's
// registry.
void RegisterLibrary(swarmanoid::PluginRegistrar& c_registrar, const std::vector<SRegistration>& vec_entries);

}  // namespace argos::compat

// `used`: emitted in every file that includes this header (one copy per library: they are
// inline), whatever the optimiser makes of the registrations (clang at -O1 drops an unread
// static array of their addresses).
extern "C" __attribute__((visibility("default"), used)) inline int swarmanoid_plugin_abi_version() {
  return ARGOS_SWARMANOID_PLUGIN_ABI;
}
extern "C" __attribute__((visibility("default"), used)) inline void swarmanoid_plugin_register(
    swarmanoid::PluginRegistrar* pc_registrar) {
  ::argos::compat::RegisterLibrary(*pc_registrar, ::argos::compat::LocalRegistrations());
}

namespace argos::compat {

// One registration, made while the library is loaded.
class CRegistration {
 public:
  CRegistration(EPluginKind e_kind, const char* str_label, const char* str_class, void* (*pf_maker)()) {
    LocalRegistrations().push_back({e_kind, str_label, str_class, pf_maker});
    // The entry points exist in this library because a registration uses them.
    static void* volatile entry_points[] = {reinterpret_cast<void*>(&swarmanoid_plugin_register),
                                            reinterpret_cast<void*>(&swarmanoid_plugin_abi_version)};
    (void)entry_points;
  }
};

}  // namespace argos::compat
