#include "common/plugin/plugin.h"

#include <algorithm>

#include "common/configuration/config_node.h"

namespace swarmanoid {

Plugin::~Plugin() = default;
PluginRegistrar::~PluginRegistrar() = default;

std::vector<std::string> PluginInfo::ParameterNames() const {
  std::vector<std::string> names;
  for (const auto& p : parameters) names.push_back(p.name);
  return names;
}

void PluginRegistry::Add(PluginInfo info, PluginFactory factory) {
  if (info.library.empty()) info.library = current_library_;
  const Key key{info.kind, info.robot_state, info.name};
  if (auto it = entries_.find(key); it != entries_.end()) {
    const std::string of = info.robot_state.empty() ? "" : " (for " + info.robot_state + ")";
    throw InputError("cannot register " + info.kind + " '" + info.name + "'" + of + " from " +
                     (info.library.empty() ? "<built in>" : info.library) +
                     ": the name is already taken by " +
                     (it->second.info.library.empty() ? "<built in>" : it->second.info.library));
  }
  entries_.emplace(key, Entry{std::move(info), std::move(factory)});
}

const PluginRegistry::Entry* PluginRegistry::Find(const std::string& kind, const std::string& name,
                                                  const std::string& robot_state) const {
  auto it = entries_.find(Key{kind, robot_state, name});
  return it == entries_.end() ? nullptr : &it->second;
}

std::vector<const PluginRegistry::Entry*> PluginRegistry::All() const {
  std::vector<const Entry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

std::vector<std::string> PluginRegistry::Names(const std::string& kind) const {
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (key.kind == kind) out.push_back(key.name);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::string> PluginRegistry::Names(const std::string& kind, const std::string& robot_state) const {
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (key.kind == kind && key.robot_state == robot_state) out.push_back(key.name);
  return out;
}

std::vector<std::string> PluginRegistry::Carriers(const PluginInfo& device) const {
  std::vector<std::string> out = device.robots;
  const std::string element = device.name.substr(0, device.name.find(':'));
  for (const auto& [key, e] : entries_) {
    if (key.kind != "entity") continue;
    const auto& carried = e.info.devices;
    if (std::find(carried.begin(), carried.end(), element) == carried.end()) continue;
    if (std::find(out.begin(), out.end(), key.name) == out.end()) out.push_back(key.name);
  }
  return out;
}

void PluginRegistry::ThrowUnknown(const std::string& kind, const std::string& name) const {
  std::string message = "no " + kind + " named '" + name + "' is registered";
  const auto names = Names(kind);
  const std::string near = NearestName(name, names);
  if (!near.empty()) {
    message += "; did you mean '" + near + "'?";
  } else if (!names.empty()) {
    message += "; known:";
    for (const auto& n : names) message += " " + n;
  }
  throw InputError(message);
}

}  // namespace swarmanoid
