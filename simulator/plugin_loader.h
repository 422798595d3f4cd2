#pragma once
// Loads plugin libraries with dlopen and registers what they declare into a registry.
// Search order for a library named in the XML: SWARMANOID_PLUGIN_PATH (colon-separated), the
// build tree's plugin folder, the install folder, then the XML file's folder. "lib" and ".so"
// may be left out. When every attempt fails, the error lists each path tried with its dlerror.
// A library that every user may write (the file or its folder) is refused: loading one is
// running code (docs/reliability.md: library= is code, as trusted as a program).
#include <string>
#include <vector>

#include "common/plugin/plugin.h"

namespace swarmanoid::sim {

class PluginLoader {
 public:
  explicit PluginLoader(PluginRegistry& registry);
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // Loads every core plugin (libswarmanoid_*.so) found in the plugin folders.
  void LoadCorePlugins();
  // Loads a library by name or path; returns its resolved path. Loading the same file twice
  // is a no-op.
  std::string Load(const std::string& name, const std::string& xml_dir);
  // The folders searched, in order (xml_dir last when given).
  std::vector<std::string> SearchDirs(const std::string& xml_dir) const;

  const std::vector<std::string>& Loaded() const { return loaded_; }

 private:
  void LoadResolved(const std::string& path, void* handle);

  PluginRegistry& registry_;
  std::vector<void*> handles_;
  std::vector<std::string> loaded_;  // canonical paths
};

}  // namespace swarmanoid::sim
