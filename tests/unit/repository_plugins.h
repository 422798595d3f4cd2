#pragma once
// The behavior repository's behaviors and utilities in a registry of their own: its
// registrations (user/behaviors/behaviors_plugin.cpp) are compiled into the unit tests, as into a
// robot executable, so that controllers wired by hand find behaviors by name.
#include "common/plugin/plugin.h"

namespace swarmanoid::testing {

inline const PluginRegistry& RepositoryPlugins() {
  static const PluginRegistry registry = [] {
    PluginRegistry r;
    r.SetCurrentLibrary("user/behaviors");
    detail::RegisterLocalPlugins(r);
    return r;
  }();
  return registry;
}

}  // namespace swarmanoid::testing
