#pragma once
// Plugin records and registration. Every plugin (controller, sensor, actuator, physics engine,
// entity, medium, loop functions, visualization, behavior, utility) registers itself with one
// macro per kind, which records its name, description, author and declared XML parameters. A library collects its macros in a
// list private to that library; its one extern "C" entry point, swarmanoid_plugin_register,
// hands them to the registry it is given. No global registry exists: the simulator (or the
// robot runtime, or a test) owns one.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "common/utility/errors.h"

namespace swarmanoid {

// Bumped whenever a header that plugins compile against changes incompatibly (2: behaviors,
// utilities and media became plugin kinds; controllers are hosted by ControllerHost; 3:
// controllers and behaviors report their state machines' current states).
inline constexpr int kPluginAbiVersion = 3;

// The root of every plugin object, so that one factory type serves every kind.
class Plugin {
 public:
  virtual ~Plugin();
};

// One XML attribute a plugin takes.
struct ParameterSpec {
  std::string name;
  std::string type;           // "double", "int", "bool", "string", "vector3", "degrees", "color", ...
  std::string default_value;  // "" when required
  std::string unit;           // "m", "cm/s", "ticks", "" when unitless
  std::string doc;            // one line
};

struct PluginInfo {
  std::string kind;  // "controller", "sensor", "actuator", "physics_engine", "entity", ...
  std::string name;  // the XML label; sensors and actuators: "name:implementation"
  std::string short_description;
  std::string long_description;
  std::string author;
  std::vector<ParameterSpec> parameters;
  // Sensors and actuators: the entity types that carry the device, besides those whose
  // `devices` name it (empty, and no robot naming it: any robot).
  std::vector<std::string> robots;
  // Entity types that are robots: the XML names of the devices the robot carries (its device
  // table, common/robots/<robot>/<robot>_devices.h).
  std::vector<std::string> devices;
  // Behaviors: the robot state they step on ("CCI_FootBotState"); part of the registry's key,
  // so that behaviors of different robots may share a name. Empty for the other kinds.
  std::string robot_state;
  // Accept attributes beyond `parameters` (controllers whose behaviors declare their own).
  bool open_parameters = false;
  // Filled by the registry: the library the plugin came from.
  std::string library;

  std::vector<std::string> ParameterNames() const;
};

using PluginFactory = std::function<std::unique_ptr<Plugin>()>;

// What a library's entry point registers into.
class PluginRegistrar {
 public:
  virtual ~PluginRegistrar();
  virtual void Add(PluginInfo info, PluginFactory factory) = 0;
};

// A registry: records by (kind, robot state, name), refusing a second plugin under a taken name.
class PluginRegistry : public PluginRegistrar {
 public:
  struct Entry {
    PluginInfo info;
    PluginFactory factory;
  };

  // Library name recorded into the infos registered from now on.
  void SetCurrentLibrary(std::string library) { current_library_ = std::move(library); }
  void Add(PluginInfo info, PluginFactory factory) override;

  // The entry of kind/name (of a robot state: behaviors), or null.
  const Entry* Find(const std::string& kind, const std::string& name, const std::string& robot_state = "") const;
  std::vector<const Entry*> All() const;
  // The names of a kind (of every robot state), sorted.
  std::vector<std::string> Names(const std::string& kind) const;
  // The entity types that carry a sensor or actuator: those its record names, and the robots
  // whose records list its XML name ("differential_steering" for "differential_steering:default").
  std::vector<std::string> Carriers(const PluginInfo& device) const;
  // The names of a kind for one robot state, sorted.
  std::vector<std::string> Names(const std::string& kind, const std::string& robot_state) const;

  // Creates kind/name as T; InputError naming the kind, the name and the near miss if unknown.
  template <typename T>
  std::unique_ptr<T> Create(const std::string& kind, const std::string& name) const {
    const Entry* e = Find(kind, name);
    if (!e) ThrowUnknown(kind, name);
    std::unique_ptr<Plugin> p = e->factory();
    T* typed = dynamic_cast<T*>(p.get());
    if (!typed) throw LogicError("plugin " + kind + " '" + name + "' does not implement the " + kind + " interface");
    p.release();
    return std::unique_ptr<T>(typed);
  }
  [[noreturn]] void ThrowUnknown(const std::string& kind, const std::string& name) const;
  // Drops every entry (their factories live in the libraries: call before unloading them).
  void Clear() { entries_.clear(); }

 private:
  struct Key {
    std::string kind, robot_state, name;
    bool operator<(const Key& o) const {
      return kind != o.kind ? kind < o.kind : robot_state != o.robot_state ? robot_state < o.robot_state : name < o.name;
    }
  };
  std::map<Key, Entry> entries_;
  std::string current_library_;
};

namespace detail {
using Registration = void (*)(PluginRegistrar&);
// The list of one library's registrations: hidden, so every shared library has its own.
__attribute__((visibility("hidden"))) std::vector<Registration>& LocalRegistrations();
// Registers everything of the calling library (or executable, when linked statically).
__attribute__((visibility("hidden"))) void RegisterLocalPlugins(PluginRegistrar& registrar);
struct AutoRegister {
  explicit AutoRegister(Registration r) { LocalRegistrations().push_back(r); }
};
inline PluginInfo WithKind(const char* kind, PluginInfo info) {
  info.kind = kind;
  return info;
}
}  // namespace detail

}  // namespace swarmanoid

#define SWARMANOID_CONCAT_(a, b) a##b
#define SWARMANOID_CONCAT(a, b) SWARMANOID_CONCAT_(a, b)

// SWARMANOID_REGISTER_PLUGIN(kind, Base, Class, {.name = ..., .short_description = ..., ...})
#define SWARMANOID_REGISTER_PLUGIN(KIND, BASE, CLASS, ...)                                      \
  static_assert(std::is_base_of_v<BASE, CLASS>, #CLASS " must derive from " #BASE);            \
  namespace {                                                                                  \
  const ::swarmanoid::detail::AutoRegister SWARMANOID_CONCAT(swarmanoid_registration_, __LINE__)( \
      [](::swarmanoid::PluginRegistrar& registrar) {                                           \
        registrar.Add(::swarmanoid::detail::WithKind(KIND, ::swarmanoid::PluginInfo __VA_ARGS__), \
                      [] { return std::unique_ptr<::swarmanoid::Plugin>(std::make_unique<CLASS>()); }); \
      });                                                                                      \
  }
