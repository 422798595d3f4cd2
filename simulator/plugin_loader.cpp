#include "simulator/plugin_loader.h"
#include "simulator/plugin_path.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "common/logging/log.h"
#include "common/utility/errors.h"

#ifndef SWARMANOID_BUILD_PLUGIN_DIR
#define SWARMANOID_BUILD_PLUGIN_DIR ""
#endif
#ifndef SWARMANOID_INSTALL_PLUGIN_DIR
#define SWARMANOID_INSTALL_PLUGIN_DIR ""
#endif

namespace fs = std::filesystem;

namespace swarmanoid::sim {
namespace {

using AbiFn = int (*)();
using RegisterFn = void (*)(PluginRegistrar*);

// Why `library` (a resolved path) is open to every user, or "" when it is not: the file or its
// folder is writable by others.
std::string WorldWritable(const std::string& library) {
  struct stat s {};
  if (::stat(library.c_str(), &s) == 0 && (s.st_mode & S_IWOTH)) return "the file is writable by every user";
  const std::string folder = fs::path(library).parent_path().string();
  if (::stat(folder.empty() ? "." : folder.c_str(), &s) == 0 && (s.st_mode & S_IWOTH))
    return "its folder " + folder + " is writable by every user";
  return "";
}

std::string Canonical(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

}  // namespace

PluginLoader::PluginLoader(PluginRegistry& registry) : registry_(registry) {}

PluginLoader::~PluginLoader() {
  // The libraries stay loaded until the process ends: an exception thrown by a plugin may still
  // be on its way to a handler (its type's code in the library), and a plugin's static objects
  // may outlive the simulation. Only the registry's factories are dropped.
  registry_.Clear();
}

std::vector<std::string> PluginPathFolders() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("SWARMANOID_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':')) {
      if (d.empty()) continue;
      // A relative folder is relative to the current folder now, not to wherever a library
      // path made from it is opened (a batch's runs start in their own folders).
      std::error_code ec;
      const fs::path absolute = fs::absolute(d, ec);
      dirs.push_back(ec ? d : absolute.lexically_normal().string());
    }
  }
  return dirs;
}

void MakePluginPathAbsolute() {
  if (!std::getenv("SWARMANOID_PLUGIN_PATH")) return;
  std::string value;
  for (const auto& d : PluginPathFolders()) value += (value.empty() ? "" : ":") + d;
  ::setenv("SWARMANOID_PLUGIN_PATH", value.c_str(), 1);
}

std::vector<std::string> PluginLoader::SearchDirs(const std::string& xml_dir) const {
  // The plugin folders first: a library beside an experiment file that someone sent cannot
  // stand in for an installed one of the same name.
  std::vector<std::string> dirs = PluginPathFolders();
  for (const char* d : {SWARMANOID_BUILD_PLUGIN_DIR, SWARMANOID_INSTALL_PLUGIN_DIR})
    if (*d) dirs.emplace_back(d);
  if (!xml_dir.empty()) dirs.push_back(xml_dir);
  return dirs;
}

void PluginLoader::LoadCorePlugins() {
  std::vector<std::string> found;
  std::vector<std::string> names;  // one library per file name: the first folder wins
  for (const auto& dir : SearchDirs("")) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> here;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("libswarmanoid_", 0) == 0 && entry.path().extension() == ".so") here.push_back(entry.path());
    }
    std::sort(here.begin(), here.end());
    for (const auto& p : here) {
      const std::string name = p.filename().string();
      if (std::find(names.begin(), names.end(), name) != names.end()) continue;
      names.push_back(name);
      found.push_back(p.string());
    }
  }
  // A broken core plugin (half-built, wrong ABI) must not stop experiments that do not use it:
  // warn, skip it, and let a missing name be reported where the experiment asks for it.
  for (const auto& path : found) {
    try {
      Load(path, "");
    } catch (const InputError& e) {
      LogWarning() << "skipping a core plugin: " << e.what();
    }
  }
}

std::string PluginLoader::Load(const std::string& name, const std::string& xml_dir) {
  // Candidate file names: as given, then with lib prefix and .so suffix.
  std::vector<std::string> files = {name};
  const fs::path p(name);
  const std::string stem = p.filename().string();
  const std::string parent = p.parent_path().string();
  auto with = [&](const std::string& f) { return parent.empty() ? f : parent + "/" + f; };
  if (stem.rfind("lib", 0) != 0) files.push_back(with("lib" + stem));
  if (p.extension() != ".so") {
    files.push_back(with(stem + ".so"));
    if (stem.rfind("lib", 0) != 0) files.push_back(with("lib" + stem + ".so"));
  }

  std::vector<std::string> candidates;
  if (p.is_absolute()) {
    candidates = files;
  } else {
    for (const auto& dir : SearchDirs(xml_dir))
      for (const auto& f : files) candidates.push_back((fs::path(dir) / f).string());
  }

  std::ostringstream tried;
  for (const auto& path : candidates) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried << "\n  " << path << ": no such file";
      continue;
    }
    const std::string canonical = Canonical(path);
    if (std::find(loaded_.begin(), loaded_.end(), canonical) != loaded_.end()) return canonical;
    // Code that any user of the machine could have replaced is not loaded.
    if (const std::string why = WorldWritable(canonical); !why.empty())
      throw InputError("refusing to load the library " + canonical + ": " + why +
                       ", so any user of this machine could have replaced it (chmod o-w it)");
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* err = dlerror();
      tried << "\n  " << path << ": " << (err ? err : "dlopen failed");
      continue;
    }
    LoadResolved(canonical, handle);
    return canonical;
  }
  throw InputError("cannot load the library '" + name + "'; tried:" + tried.str());
}

void PluginLoader::LoadResolved(const std::string& path, void* handle) {
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "swarmanoid_plugin_abi_version"));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, "swarmanoid_plugin_register"));
  if (!abi || !reg) {
    dlclose(handle);
    throw InputError("the library " + path +
                     " is not a swarmanoid plugin: it lacks the symbol " +
                     (abi ? "swarmanoid_plugin_register" : "swarmanoid_plugin_abi_version") +
                     " (build it with swarmanoid_add_plugin or swarmanoid_add_controller)");
  }
  if (abi() != kPluginAbiVersion) {
    const int found = abi();
    dlclose(handle);
    throw InputError("the library " + path + " was built for plugin ABI version " +
                     std::to_string(found) + ", but this swarmanoid has version " +
                     std::to_string(kPluginAbiVersion) + ": rebuild it");
  }
  handles_.push_back(handle);
  loaded_.push_back(path);
  registry_.SetCurrentLibrary(path);
  reg(&registry_);
  registry_.SetCurrentLibrary("");
}

}  // namespace swarmanoid::sim
