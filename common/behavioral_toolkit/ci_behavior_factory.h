#pragma once
// BehaviorFactory<TState>: behaviors by name, so that <params root_behavior="..."> can pick the
// root behavior. An object each behavior controller owns, not a global registry.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/configuration/config_node.h"
#include "common/utility/errors.h"

namespace swarmanoid {

template <typename TState>
class BehaviorFactory {
 public:
  using Creator = std::function<std::unique_ptr<CCI_Behavior<TState>>()>;

  // InputError when `name` is taken: nothing is overwritten silently.
  void Register(const std::string& name, Creator creator) {
    if (!entries_.emplace(name, std::move(creator)).second)
      throw InputError("a behavior named '" + name + "' is already registered");
  }
  template <typename TBehavior>
  void Register(const std::string& name) {
    Register(name, [] { return std::unique_ptr<CCI_Behavior<TState>>(std::make_unique<TBehavior>()); });
  }

  bool Has(const std::string& name) const { return entries_.count(name) != 0; }
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& [name, creator] : entries_) names.push_back(name);
    return names;
  }

  // InputError naming the unknown behavior, the near miss and the known names.
  std::unique_ptr<CCI_Behavior<TState>> Create(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) throw InputError(UnknownMessage(name));
    return it->second();
  }

  std::string UnknownMessage(const std::string& name) const {
    std::string message = "unknown behavior '" + name + "'";
    const std::string near = NearestName(name, Names());
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    message += entries_.empty() ? std::string(" (no behaviors are registered)") : " (known:";
    if (!entries_.empty()) {
      for (const auto& [n, creator] : entries_) message += " " + n;
      message += ")";
    }
    return message;
  }

 private:
  std::map<std::string, Creator> entries_;
};

}  // namespace swarmanoid
