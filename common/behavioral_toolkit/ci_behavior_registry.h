#pragma once
// Behaviors as plugins. A behavior registers itself with one macro, like every other plugin:
//
//   SWARMANOID_REGISTER_BEHAVIOR(RandomWalk, {.name = "random_walk",
//                                             .short_description = "...", .author = "..."})
//
// recorded under the kind "behavior" and the robot state it steps on (BehaviorState<CLASS>, e.g.
// "CCI_FootBotState"), with its declared parameters (when the record leaves them out: those of
// a default-constructed CLASS, CCI_Behavior::Parameters). Behaviors for different robot states
// may share a name. The repository's behaviors (user/behaviors/) are one plugin library; the
// simulator loads it as a core plugin, a robot executable links it in.
//
// BehaviorRegistry<TState> is the view of one registry that a host needs: the behaviors of TState
// by name (CCI_BehaviorController's root_behavior, the Lua toolkit's behavior(name)).
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/plugin/plugin.h"
#include "common/utility/errors.h"

namespace swarmanoid {

inline constexpr const char* kBehaviorKind = "behavior";

// The name a robot state is registered under: its class name without namespaces
// ("CCI_FootBotState"), the same in every library and for an incomplete type (it is read from
// the compiler's name of this function, GCC's and clang's "[with T = ...]" / "[T = ...]").
template <typename TState>
std::string RobotStateName() {
  const std::string_view f = __PRETTY_FUNCTION__;
  const std::size_t at = f.find("TState = ");
  if (at == std::string_view::npos) return std::string(f);
  std::string_view name = f.substr(at + 9);
  name = name.substr(0, name.find_first_of(";]"));
  if (const auto colon = name.rfind("::"); colon != std::string_view::npos) name = name.substr(colon + 2);
  return std::string(name);
}

namespace detail {
template <typename TState>
std::type_identity<TState> StateOf(const CCI_Behavior<TState>*);
}  // namespace detail

// The robot state a behavior class steps on (its CCI_Behavior<TState> base; not TBehavior::State,
// which a behavior's own member named State hides).
template <typename TBehavior>
using BehaviorState = typename decltype(detail::StateOf(static_cast<TBehavior*>(nullptr)))::type;

namespace detail {

// What a behavior factory hands out of its library: the registry's factories make Plugins, and
// a behavior is not one. Only BehaviorRegistry<TState> opens it, for entries of TState.
template <typename TState>
class BehaviorBox final : public Plugin {
 public:
  explicit BehaviorBox(std::unique_ptr<CCI_Behavior<TState>> behavior) : behavior_(std::move(behavior)) {}
  std::unique_ptr<CCI_Behavior<TState>> Take() { return std::move(behavior_); }

 private:
  std::unique_ptr<CCI_Behavior<TState>> behavior_;
};

template <typename TBehavior>
PluginInfo BehaviorInfo(PluginInfo info) {
  info.kind = kBehaviorKind;
  info.robot_state = RobotStateName<BehaviorState<TBehavior>>();
  if constexpr (std::is_default_constructible_v<TBehavior>)
    if (info.parameters.empty()) info.parameters = TBehavior().Parameters();
  return info;
}

}  // namespace detail

template <typename TState>
class BehaviorRegistry {
 public:
  using Behavior = CCI_Behavior<TState>;

  explicit BehaviorRegistry(const PluginRegistry& registry) : registry_(registry), state_(RobotStateName<TState>()) {}

  const PluginRegistry::Entry* Find(const std::string& name) const {
    return registry_.Find(kBehaviorKind, name, state_);
  }
  bool Has(const std::string& name) const { return Find(name) != nullptr; }
  std::vector<std::string> Names() const { return registry_.Names(kBehaviorKind, state_); }

  // A new behavior, which knows the registry (CCI_Behavior::Plugins). InputError naming the
  // unknown behavior, the near miss and the known names.
  std::unique_ptr<Behavior> Create(const std::string& name) const {
    const PluginRegistry::Entry* entry = Find(name);
    if (!entry) throw InputError(UnknownMessage(name));
    std::unique_ptr<Plugin> made = entry->factory();
    // The entry is of TState (the registry's key says so): the box is a BehaviorBox<TState>.
    std::unique_ptr<Behavior> behavior = static_cast<detail::BehaviorBox<TState>&>(*made).Take();
    if (!behavior) throw LogicError("behavior '" + name + "': its factory made nothing");
    behavior->SetPlugins(&registry_);
    return behavior;
  }

  std::string UnknownMessage(const std::string& name) const {
    const auto names = Names();
    std::string message = "unknown behavior '" + name + "'";
    const std::string near = NearestName(name, names);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    if (names.empty()) return message + " (no behaviors for the " + state_ + " are registered)";
    message += " (known:";
    for (const auto& n : names) message += " " + n;
    return message + ")";
  }

  const PluginRegistry& Registry() const { return registry_; }

 private:
  const PluginRegistry& registry_;
  std::string state_;
};

}  // namespace swarmanoid

// SWARMANOID_REGISTER_BEHAVIOR(Class, {.name = "xml_name", .short_description = ..., ...});
// Class derives from CCI_Behavior<TState> (BehaviorState<Class> fails to compile otherwise).
#define SWARMANOID_REGISTER_BEHAVIOR(CLASS, ...)                                                       \
  namespace {                                                                                          \
  const ::swarmanoid::detail::AutoRegister SWARMANOID_CONCAT(swarmanoid_registration_, __LINE__)(      \
      [](::swarmanoid::PluginRegistrar& registrar) {                                                   \
        registrar.Add(::swarmanoid::detail::BehaviorInfo<CLASS>(::swarmanoid::PluginInfo __VA_ARGS__), \
                      [] {                                                                             \
                        return std::unique_ptr<::swarmanoid::Plugin>(                                  \
                            std::make_unique<::swarmanoid::detail::BehaviorBox<::swarmanoid::BehaviorState<CLASS>>>( \
                                std::make_unique<CLASS>()));                                           \
                      });                                                                              \
      });                                                                                              \
  }
