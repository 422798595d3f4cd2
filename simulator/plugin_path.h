#pragma once
// SWARMANOID_PLUGIN_PATH, the plugin folders the environment adds (searched first: see
// simulator/plugin_loader.h). Its folders are colon-separated; a relative one is relative to the
// current folder of the process that reads the variable.
#include <string>
#include <vector>

namespace swarmanoid::sim {

// The variable's folders, in order, relative ones made absolute against the current folder.
std::vector<std::string> PluginPathFolders();
// Rewrites the variable with absolute folders, for processes started in another folder (a
// batch's runs start in their own).
void MakePluginPathAbsolute();

}  // namespace swarmanoid::sim
