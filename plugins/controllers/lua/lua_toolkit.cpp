#include "plugins/controllers/lua/lua_toolkit.h"

#include <tinyxml2.h>

#include <algorithm>
#include <memory>
#include <new>
#include <string>
#include <utility>

#include "common/behavioral_toolkit/ci_behavior_registry.h"
#include "common/behavioral_toolkit/ci_utility.h"
#include "common/behavioral_toolkit/fsm.h"
#include "plugins/controllers/lua/lua_robot.h"

namespace swarmanoid::lua {
namespace {

using FootBotBehavior = CCI_Behavior<CCI_FootBotState>;
constexpr const char* kBehaviorMeta = "swarmanoid.behavior";
constexpr const char* kFsmMeta = "swarmanoid.fsm";
// Utility objects (utility.filter_vector(...)), under the context's kFilter metatable slot.
constexpr const char* kUtilityMeta = "swarmanoid.utility";
// Where InstallToolkit keeps the host's registry, in the Lua registry (a userdata holding the
// pointer).
constexpr const char* kPluginsKey = "swarmanoid.plugins";

const PluginRegistry* RegisteredPlugins(lua_State* L) {
  lua_getfield(L, LUA_REGISTRYINDEX, kPluginsKey);
  const auto* slot = static_cast<const PluginRegistry* const*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return slot ? *slot : nullptr;
}

// The host's plugin registry, or a Lua error saying what `what` needs it for.
const PluginRegistry& Plugins(lua_State* L, const char* what) {
  const PluginRegistry* plugins = RegisteredPlugins(L);
  if (!plugins) luaL_error(L, "%s: this script's host has no plugin registry (behaviors and utilities are found there)", what);
  return *plugins;
}

// ---- behavior(name, params) ----

struct BehaviorBox {
  FootBotBehavior* behavior = nullptr;  // owned
  std::size_t charged = 0;              // bytes charged to the budget for it
};

// What a C++ behavior is charged (bytes): a bound on the repository's (follow_led_chain, the
// largest, holds three robot states), and its filters' windows.
constexpr std::size_t kBehaviorCharge = 32 * 1024;
constexpr std::size_t kWindowCharge = 3 * 16;  // bytes per tick of a filter window

FootBotBehavior& CheckBehavior(lua_State* L, int index) {
  auto* box = static_cast<BehaviorBox*>(
      Context::Of(L).CheckUserdata(L, index, Context::Meta::kBehavior, "behavior"));
  if (!box->behavior) luaL_error(L, "this behavior failed to initialise");
  return *box->behavior;
}

bool IsBehavior(lua_State* L, int index) {
  return Context::Of(L).TestUserdata(L, index, Context::Meta::kBehavior) != nullptr;
}

// What a ConfigError says, without its location (the Lua error carries the script's).
std::string Reason(const ConfigError& e) {
  const std::string what = e.what();
  if (!e.Attribute().empty()) {
    const std::string marker = "attribute '" + e.Attribute() + "': ";
    if (auto at = what.find(marker); at != std::string::npos) return what.substr(at + marker.size());
  }
  const std::string marker = "<" + e.Element() + ">: ";
  if (auto at = what.find(marker); at != std::string::npos) return what.substr(at + marker.size());
  return what;
}

// The attribute text of a parameter value: numbers round-trip exactly, colours as "r,g,b".
std::string ValueText(lua_State* L, int index, const std::string& behavior, const std::string& key) {
  switch (lua_type(L, index)) {
    case LUA_TNUMBER: return NumberText(L, index);
    case LUA_TBOOLEAN: return lua_toboolean(L, index) ? "true" : "false";
    case LUA_TSTRING: return lua_tostring(L, index);
    case LUA_TTABLE: return CheckColor(L, index).ToString();
    default:
      luaL_error(L, "behavior '%s' parameter '%s': expected a number, a string, a boolean or a colour, found a %s",
                 behavior.c_str(), key.c_str(), luaL_typename(L, index));
      return {};
  }
}

int NewBehavior(lua_State* L) {
  Context& c = Context::Of(L);
  const std::string name = luaL_checkstring(L, 1);
  const bool has_params = !lua_isnoneornil(L, 2);
  if (has_params) luaL_checktype(L, 2, LUA_TTABLE);
  if (*c.Kind().state_type != typeid(CCI_FootBotState))
    luaL_error(L, "behavior('%s'): scripts compose foot-bot behaviors; this robot is a %s",
               name.c_str(), RobotKindName(c.Kind()));
  const BehaviorRegistry<CCI_FootBotState> behaviors(Plugins(L, "behavior"));
  const PluginRegistry::Entry* entry = behaviors.Find(name);
  if (!entry) luaL_error(L, "%s", behaviors.UnknownMessage(name).c_str());

  // The userdata first: whatever fails below, the collector frees the behavior.
  auto* box = new (lua_newuserdatauv(L, sizeof(BehaviorBox), 0)) BehaviorBox{};
  luaL_setmetatable(L, kBehaviorMeta);
  std::size_t charge = kBehaviorCharge;
  if (has_params && lua_getfield(L, 2, "window") == LUA_TNUMBER && lua_tonumber(L, -1) > 0)
    charge += kWindowCharge * static_cast<std::size_t>(std::min(lua_tonumber(L, -1), 1e6));
  if (has_params) lua_pop(L, 1);
  if (!c.Charge(charge))
    luaL_error(L, "behavior '%s': memory limit of %d MB exceeded", name.c_str(),
               static_cast<int>(c.GetLimits().memory_bytes >> 20));
  box->charged = charge;
  std::unique_ptr<FootBotBehavior> created = behaviors.Create(name);
  FootBotBehavior& b = *created;
  box->behavior = created.release();

  // The table's keys are parameter names without the behavior's prefix (full names work too).
  std::string prefix = b.ParameterPrefix();
  if (prefix.empty()) prefix = name;
  const bool open = entry->info.open_parameters;  // lua_behavior: everything goes to its script
  std::vector<std::string> declared, short_names;
  for (const auto& spec : b.Parameters()) {
    declared.push_back(spec.name);
    const std::string head = prefix + "_";
    short_names.push_back(spec.name.rfind(head, 0) == 0 ? spec.name.substr(head.size()) : spec.name);
  }
  std::vector<std::string> keys;
  if (has_params) {
    lua_pushnil(L);
    while (lua_next(L, 2) != 0) {
      if (lua_type(L, -2) != LUA_TSTRING)
        luaL_error(L, "behavior '%s': parameter names are strings, found a %s", name.c_str(), luaL_typename(L, -2));
      keys.emplace_back(lua_tostring(L, -2));
      lua_pop(L, 1);
    }
  }
  // Sorted: the first unknown name reported is the same on every run.
  std::sort(keys.begin(), keys.end());

  tinyxml2::XMLDocument doc;
  tinyxml2::XMLElement* element = doc.NewElement("params");
  doc.InsertEndChild(element);
  for (const std::string& key : keys) {
    std::string attribute;
    if (!open && std::find(declared.begin(), declared.end(), key) != declared.end())
      attribute = key;
    else if (open || std::find(declared.begin(), declared.end(), prefix + "_" + key) != declared.end())
      attribute = prefix + "_" + key;
    if (attribute.empty()) {
      std::string message = "behavior '" + name + "': unknown parameter '" + key + "'";
      const std::string near = NearestName(key, short_names);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      message += short_names.empty() ? std::string(" (it takes none)") : " (it takes:";
      for (const auto& n : short_names) message += " " + n;
      if (!short_names.empty()) message += ")";
      luaL_error(L, "%s", message.c_str());
    }
    lua_getfield(L, 2, key.c_str());
    element->SetAttribute(attribute.c_str(), ValueText(L, -1, name, key).c_str());
    lua_pop(L, 1);
  }

  // The behavior's own Init checks the values, as it does for a C++ controller's <params>.
  std::string error;
  try {
    b.Init(ConfigNode(element, std::make_shared<const std::string>(c.ScriptPath())));
  } catch (const ConfigError& e) {
    std::string parameter = e.Attribute();
    if (parameter.rfind(prefix + "_", 0) == 0) parameter = parameter.substr(prefix.size() + 1);
    error = "behavior '" + name + "'" + (parameter.empty() ? std::string() : " parameter '" + parameter + "'") +
            ": " + Reason(e);
  } catch (const LogicError& e) {
    c.NoteLogicError();
    error = "behavior '" + name + "': " + e.what();
  } catch (const std::exception& e) {
    error = "behavior '" + name + "': " + e.what();
  }
  if (!error.empty()) luaL_error(L, "%s", error.c_str());
  return 1;
}

// Steps `b` on `state`, naming the behavior in any error.
void StepBehavior(lua_State* L, FootBotBehavior& b, CCI_FootBotState& state) {
  std::string error;
  try {
    b.Step(state);
  } catch (const LogicError& e) {
    Context::Of(L).NoteLogicError();
    error = "behavior " + b.Name() + ": " + e.what();
  } catch (const std::exception& e) {
    error = "behavior " + b.Name() + ": " + e.what();
  }
  if (!error.empty()) luaL_error(L, "%s", error.c_str());
}

// b:step([state]): one step on `state`, the robot's state by default.
int BehaviorStep(lua_State* L) {
  FootBotBehavior& b = CheckBehavior(L, 1);
  StepBehavior(L, b, OptFootBotState(L, 2));
  return 0;
}
int BehaviorReset(lua_State* L) {
  CheckBehavior(L, 1).Reset();
  return 0;
}
int BehaviorDestroy(lua_State* L) {
  CheckBehavior(L, 1).Destroy();
  return 0;
}
int BehaviorName(lua_State* L) {
  lua_pushstring(L, CheckBehavior(L, 1).Name().c_str());
  return 1;
}
// b:state_id() and b:state(): the behavior's FSM state (every behavior is an FSM), nil for a
// behavior without states.
int BehaviorStateId(lua_State* L) {
  const FootBotBehavior& b = CheckBehavior(L, 1);
  if (b.HasStates())
    lua_pushinteger(L, b.GetStateID());
  else
    lua_pushnil(L);
  return 1;
}
int BehaviorStateName(lua_State* L) {
  const FootBotBehavior& b = CheckBehavior(L, 1);
  if (b.HasStates())
    lua_pushstring(L, b.GetStateName().c_str());
  else
    lua_pushnil(L);
  return 1;
}
// b:parameters() -> the attribute names it reads, as a C++ controller's <params> would carry them.
int BehaviorParameters(lua_State* L) {
  const auto specs = CheckBehavior(L, 1).Parameters();
  lua_createtable(L, static_cast<int>(specs.size()), 0);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    lua_pushstring(L, specs[i].name.c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

// A behavior's report (CCI_Behavior::Report) as the fields of the table on top of the stack.
void FillReport(lua_State* L, const FootBotBehavior& b) {
  BehaviorReport report;
  b.Report(report);
  for (const auto& [key, value] : report.values) {
    if (const bool* v = std::get_if<bool>(&value)) lua_pushboolean(L, *v);
    else if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) lua_pushinteger(L, static_cast<lua_Integer>(*i));
    else if (const double* d = std::get_if<double>(&value)) lua_pushnumber(L, *d);
    else lua_pushstring(L, std::get<std::string>(value).c_str());
    lua_setfield(L, -2, key.c_str());
  }
}

int BehaviorReport(lua_State* L) {
  FootBotBehavior& b = CheckBehavior(L, 1);
  lua_newtable(L);
  FillReport(L, b);
  return 1;
}

// Metamethods are reachable from scripts (b.__gc): they check what they are given.
int BehaviorGc(lua_State* L) {
  auto* box = static_cast<BehaviorBox*>(Context::Of(L).TestUserdata(L, 1, Context::Meta::kBehavior));
  if (!box) return 0;
  delete box->behavior;
  box->behavior = nullptr;
  Context::Of(L).Refund(box->charged);
  box->charged = 0;
  return 0;
}

int BehaviorToString(lua_State* L) {
  auto* box = static_cast<BehaviorBox*>(Context::Of(L).CheckUserdata(L, 1, Context::Meta::kBehavior, "behavior"));
  lua_pushfstring(L, "behavior %s", box->behavior ? box->behavior->Name().c_str() : "(failed)");
  return 1;
}

// ---- fsm{...} ----

// The machine in its userdata; `alive` turns false when finalised (__gc may be called by hand).
struct FsmBox {
  FSM machine;
  bool alive = true;
  std::size_t charged = 0;  // bytes charged to the budget for its states and transitions
};
constexpr std::size_t kFsmCharge = 512, kFsmStateCharge = 256, kFsmTransitionCharge = 128;  // bytes

// Charges `bytes` more to the machine, or fails with a memory error.
void ChargeFsm(lua_State* L, FsmBox& box, std::size_t bytes) {
  if (!Context::Of(L).Charge(bytes))
    luaL_error(L, "fsm '%s': memory limit of %d MB exceeded", box.machine.Name().c_str(),
               static_cast<int>(Context::Of(L).GetLimits().memory_bytes >> 20));
  box.charged += bytes;
}

FSM& CheckFsm(lua_State* L, int index) {
  auto* box = static_cast<FsmBox*>(Context::Of(L).CheckUserdata(L, index, Context::Meta::kFsm, "fsm"));
  if (!box->alive) luaL_error(L, "this fsm was finalised");
  return box->machine;
}

// The state a machine method acts on: argument `index`, or the robot's state. Leaves its handle
// at the top of the stack.
CCI_RobotState& StateArgument(lua_State* L, int index) {
  if (!lua_isnoneornil(L, index)) {
    CCI_RobotState& s = CheckState(L, index);
    lua_pushvalue(L, index);
    return s;
  }
  Context& c = Context::Of(L);
  if (!c.Current()) luaL_error(L, "no robot state here: give the state, or call from step");
  c.PushCurrentHandle(L);
  return *c.Current();
}

// Runs `what` (a toolkit call that may throw InputError) and turns its error into a Lua error.
template <typename F>
void Checked(lua_State* L, const char* context, F&& what) {
  std::string error;
  try {
    what();
  } catch (const LogicError& e) {
    Context::Of(L).NoteLogicError();
    error = std::string(context) + e.what();
  } catch (const std::exception& e) {
    error = std::string(context) + e.what();
  }
  if (!error.empty()) luaL_error(L, "%s", error.c_str());
}

// Whether the value at `index` can be a state's action: a function(state, machine), a behavior,
// or a table with a step method.
bool IsAction(lua_State* L, int index) {
  if (lua_isfunction(L, index) || IsBehavior(L, index)) return true;
  if (!lua_istable(L, index)) return false;
  const bool has_step = lua_getfield(L, index, "step") == LUA_TFUNCTION;
  lua_pop(L, 1);
  return has_step;
}

// fsm{name =, states =, start =, transitions =}
//   states       {"a", "b"} (ids 1, 2, ...), or {{name = "a", step = action}, ...}, or
//                {a = action, b = action} (ids in the names' sorted order); an action is a
//                function(state, machine), a behavior, or a table with a step method
//   transitions  {{from = "a", to = "b", label = "go", when = function(state, machine)}, ...};
//                label defaults to the target's name; when is optional (machine:step tests it)
//   start        the start state's name (default: the first)
int NewFsm(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_getfield(L, 1, "name");
  const std::string name = lua_isnil(L, -1) ? "fsm" : luaL_checkstring(L, -1);
  lua_pop(L, 1);

  FsmBox& box = *new (lua_newuserdatauv(L, sizeof(FsmBox), 1)) FsmBox{FSM(name)};
  FSM& machine = box.machine;
  Context::Of(L).AddMachine(&machine);
  luaL_setmetatable(L, kFsmMeta);
  ChargeFsm(L, box, kFsmCharge);
  const int self = lua_gettop(L);
  lua_createtable(L, 0, 3);  // the machine's Lua side: actions, guards, names (by state id)
  const int data = lua_gettop(L);
  lua_newtable(L);
  const int actions = lua_gettop(L);
  lua_newtable(L);
  const int guards = lua_gettop(L);
  lua_newtable(L);
  const int names = lua_gettop(L);
  const std::string where = "fsm '" + name + "': ";

  // States, with their actions.
  if (lua_getfield(L, 1, "states") != LUA_TTABLE) luaL_error(L, "%sstates = {...} is required", where.c_str());
  const int states = lua_gettop(L);
  std::vector<std::string> state_names;
  auto add_state = [&](const std::string& state_name, int action_index) {
    const int id = static_cast<int>(state_names.size()) + 1;
    ChargeFsm(L, box, kFsmStateCharge + state_name.size());
    Checked(L, where.c_str(), [&] { machine.AddState(id, state_name); });
    state_names.push_back(state_name);
    lua_pushstring(L, state_name.c_str());
    lua_rawseti(L, names, id);
    if (action_index != 0 && !lua_isnil(L, action_index) && !(lua_isboolean(L, action_index) && lua_toboolean(L, action_index))) {
      if (!IsAction(L, action_index))
        luaL_error(L, "%sthe action of state '%s' must be a function, a behavior or a table with a step method",
                   where.c_str(), state_name.c_str());
      lua_pushvalue(L, action_index);
      lua_rawseti(L, actions, id);
    }
  };
  const lua_Unsigned n = lua_rawlen(L, states);
  if (n > 0) {
    for (lua_Unsigned i = 1; i <= n; ++i) {
      lua_rawgeti(L, states, static_cast<lua_Integer>(i));
      if (lua_type(L, -1) == LUA_TSTRING) {
        add_state(lua_tostring(L, -1), 0);
      } else if (lua_istable(L, -1)) {
        const int entry = lua_gettop(L);
        if (lua_getfield(L, entry, "name") != LUA_TSTRING)
          luaL_error(L, "%sstate %d needs a name", where.c_str(), static_cast<int>(i));
        const std::string state_name = lua_tostring(L, -1);
        lua_getfield(L, entry, "step");
        add_state(state_name, lua_gettop(L));
        lua_pop(L, 2);
      } else {
        luaL_error(L, "%sstate %d: expected a name or {name = ..., step = ...}", where.c_str(), static_cast<int>(i));
      }
      lua_pop(L, 1);
    }
  } else {
    std::vector<std::string> keys;
    lua_pushnil(L);
    while (lua_next(L, states) != 0) {
      if (lua_type(L, -2) != LUA_TSTRING) luaL_error(L, "%sstate names are strings", where.c_str());
      keys.emplace_back(lua_tostring(L, -2));
      lua_pop(L, 1);
    }
    std::sort(keys.begin(), keys.end());
    for (const auto& key : keys) {
      lua_getfield(L, states, key.c_str());
      add_state(key, lua_gettop(L));
      lua_pop(L, 1);
    }
  }
  if (state_names.empty()) luaL_error(L, "%sstates is empty", where.c_str());
  lua_pop(L, 1);  // states

  auto id_of = [&](const char* field, const std::string& state_name) {
    for (std::size_t i = 0; i < state_names.size(); ++i)
      if (state_names[i] == state_name) return static_cast<int>(i) + 1;
    std::string message = where + field + " names an unknown state '" + state_name + "'";
    const std::string near = NearestName(state_name, state_names);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    luaL_error(L, "%s", message.c_str());
    return 0;
  };

  // Transitions, with their guards.
  const int kind = lua_getfield(L, 1, "transitions");
  if (kind != LUA_TNIL && kind != LUA_TTABLE) luaL_error(L, "%stransitions must be a table", where.c_str());
  if (kind == LUA_TTABLE) {
    const int transitions = lua_gettop(L);
    const lua_Unsigned count = lua_rawlen(L, transitions);
    for (lua_Unsigned i = 1; i <= count; ++i) {
      if (lua_rawgeti(L, transitions, static_cast<lua_Integer>(i)) != LUA_TTABLE)
        luaL_error(L, "%stransition %d: expected {from = ..., to = ...}", where.c_str(), static_cast<int>(i));
      const int t = lua_gettop(L);
      if (lua_getfield(L, t, "from") != LUA_TSTRING || lua_getfield(L, t, "to") != LUA_TSTRING)
        luaL_error(L, "%stransition %d needs from = and to = state names", where.c_str(), static_cast<int>(i));
      const int from = id_of("a transition's from", lua_tostring(L, -2));
      const int to = id_of("a transition's to", lua_tostring(L, -1));
      lua_pop(L, 2);
      std::string label = state_names[to - 1];
      if (lua_getfield(L, t, "label") != LUA_TNIL) label = luaL_checkstring(L, -1);
      lua_pop(L, 1);
      ChargeFsm(L, box, kFsmTransitionCharge + label.size());
      Checked(L, where.c_str(), [&] { machine.AddTransition(from, label, to); });
      const int when = lua_getfield(L, t, "when");
      if (when != LUA_TNIL) {
        if (when != LUA_TFUNCTION)
          luaL_error(L, "%stransition %d: when must be a function(state, machine)", where.c_str(), static_cast<int>(i));
        // guards[from] = {..., {label, when}}
        if (lua_rawgeti(L, guards, from) != LUA_TTABLE) {
          lua_pop(L, 1);
          lua_newtable(L);
          lua_pushvalue(L, -1);
          lua_rawseti(L, guards, from);
        }
        lua_createtable(L, 2, 0);
        lua_pushstring(L, label.c_str());
        lua_rawseti(L, -2, 1);
        lua_pushvalue(L, -3);  // when
        lua_rawseti(L, -2, 2);
        lua_rawseti(L, -2, static_cast<lua_Integer>(lua_rawlen(L, -2) + 1));
        lua_pop(L, 1);
      }
      lua_pop(L, 2);  // when, the transition
    }
  }
  lua_pop(L, 1);  // transitions

  std::string start = state_names.front();
  if (lua_getfield(L, 1, "start") != LUA_TNIL) start = luaL_checkstring(L, -1);
  lua_pop(L, 1);
  const int start_id = id_of("start", start);
  Checked(L, where.c_str(), [&] { machine.SetStartState(start_id); });

  lua_pushvalue(L, actions);
  lua_setfield(L, data, "actions");
  lua_pushvalue(L, guards);
  lua_setfield(L, data, "guards");
  lua_pushvalue(L, names);
  lua_setfield(L, data, "names");
  lua_settop(L, data);
  lua_setiuservalue(L, self, 1);
  return 1;
}

// machine:input(label [, state]) -> whether the state changed.
int FsmInput(lua_State* L) {
  FSM& m = CheckFsm(L, 1);
  const char* label = luaL_checkstring(L, 2);
  CCI_RobotState& s = StateArgument(L, 3);
  m.Bind(s);
  bool changed = false;
  Checked(L, "", [&] { changed = m.Input(label); });
  lua_pushboolean(L, changed);
  return 1;
}

// machine:try_input(label, p [, state]): follows `label` with probability p (the robot's stream).
int FsmTryInput(lua_State* L) {
  FSM& m = CheckFsm(L, 1);
  const char* label = luaL_checkstring(L, 2);
  const double p = CheckFinite(L, 3);
  CCI_RobotState& s = StateArgument(L, 4);
  m.Bind(s);
  bool taken = false;
  Checked(L, "", [&] { taken = m.TryProbabilisticInput(label, p, s.Random()); });
  lua_pushboolean(L, taken);
  return 1;
}

// machine:step([state]) -> the state name after the step. The current state's guarded
// transitions are tried in order (the first whose when(state, machine) is true is followed),
// then the (new) current state's action runs on the state.
int FsmStep(lua_State* L) {
  FSM& m = CheckFsm(L, 1);
  CCI_RobotState& s = StateArgument(L, 2);
  const int state = lua_gettop(L);
  m.Bind(s);
  lua_getiuservalue(L, 1, 1);
  const int data = lua_gettop(L);

  lua_getfield(L, data, "guards");
  if (lua_rawgeti(L, -1, m.GetStateID()) == LUA_TTABLE) {
    const int list = lua_gettop(L);
    const lua_Unsigned n = lua_rawlen(L, list);
    for (lua_Unsigned j = 1; j <= n; ++j) {
      lua_rawgeti(L, list, static_cast<lua_Integer>(j));
      lua_rawgeti(L, -1, 2);
      lua_pushvalue(L, state);
      lua_pushvalue(L, 1);
      lua_call(L, 2, 1);
      const bool fire = lua_toboolean(L, -1);
      lua_pop(L, 1);
      if (fire) {
        lua_rawgeti(L, -1, 1);
        const std::string label = lua_tostring(L, -1);
        lua_pop(L, 2);
        Checked(L, "", [&] { m.Input(label); });
        break;
      }
      lua_pop(L, 1);
    }
  }
  lua_settop(L, data);

  lua_getfield(L, data, "actions");
  lua_rawgeti(L, -1, m.GetStateID());
  const int action = lua_gettop(L);
  if (lua_isfunction(L, action)) {
    lua_pushvalue(L, action);
    lua_pushvalue(L, state);
    lua_pushvalue(L, 1);
    lua_call(L, 2, 0);
  } else if (IsBehavior(L, action)) {
    StepBehavior(L, CheckBehavior(L, action), CheckFootBotState(L, state));
  } else if (lua_istable(L, action)) {
    lua_getfield(L, action, "step");
    lua_pushvalue(L, action);
    lua_pushvalue(L, state);
    lua_call(L, 2, 0);
  }
  lua_pushstring(L, m.GetStateName().c_str());
  return 1;
}

int FsmState(lua_State* L) {
  lua_pushstring(L, CheckFsm(L, 1).GetStateName().c_str());
  return 1;
}
int FsmStateId(lua_State* L) {
  lua_pushinteger(L, CheckFsm(L, 1).GetStateID());
  return 1;
}
int FsmReset(lua_State* L) {
  CheckFsm(L, 1).Reset();
  return 0;
}
int FsmName(lua_State* L) {
  lua_pushstring(L, CheckFsm(L, 1).Name().c_str());
  return 1;
}
int FsmStates(lua_State* L) {
  CheckFsm(L, 1);
  lua_getiuservalue(L, 1, 1);
  lua_getfield(L, -1, "names");
  // A copy: the script may not edit the machine's own list.
  const lua_Unsigned n = lua_rawlen(L, -1);
  lua_createtable(L, static_cast<int>(n), 0);
  for (lua_Unsigned i = 1; i <= n; ++i) {
    lua_rawgeti(L, -2, static_cast<lua_Integer>(i));
    lua_rawseti(L, -2, static_cast<lua_Integer>(i));
  }
  return 1;
}
int FsmGc(lua_State* L) {
  auto* box = static_cast<FsmBox*>(Context::Of(L).TestUserdata(L, 1, Context::Meta::kFsm));
  if (box && box->alive) {
    Context::Of(L).RemoveMachine(&box->machine);
    box->machine.~FSM();
    box->alive = false;
    Context::Of(L).Refund(box->charged);
    box->charged = 0;
  }
  return 0;
}
int FsmToString(lua_State* L) {
  const FSM& m = CheckFsm(L, 1);
  lua_pushfstring(L, "fsm %s (in %s)", m.Name().c_str(), m.GetStateName().c_str());
  return 1;
}

// ---- utility: the registry's utilities ----

// A utility in a userdata: a function utility's one instance (the upvalue of its closure), or an
// object of its own (utility.filter_vector(...)).
struct UtilityBox {
  CCI_Utility* utility = nullptr;  // owned; null once finalised
  std::size_t charged = 0;         // bytes charged to the budget for it
  char name[64] = {};              // for messages
};
constexpr std::size_t kUtilityCharge = 256;  // bytes: an object, besides its Footprint()

UtilityBox& CheckUtility(lua_State* L, int index) {
  auto* box = static_cast<UtilityBox*>(Context::Of(L).CheckUserdata(L, index, Context::Meta::kFilter, "utility"));
  if (!box->utility) luaL_error(L, "this utility object was finalised");
  return *box;
}

// utility.normalize_angle(a) -> a in (-pi, pi]
int NormalizeAngle(lua_State* L) {
  lua_pushnumber(L, math::Radians(CheckFinite(L, 1)).SignedNormalized().Value());
  return 1;
}

// The arguments on the stack from `first`, as `specs` declare them (missing optional ones take
// their default).
CCI_Utility::Values Arguments(lua_State* L, int first, const std::vector<ParameterSpec>& specs) {
  CCI_Utility::Values values;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const int arg = first + static_cast<int>(k);
    const ParameterSpec& spec = specs[k];
    const bool given = !lua_isnoneornil(L, arg);
    if (!given && !spec.default_value.empty()) {
      const std::string& d = spec.default_value;
      if (spec.type == "double") values.emplace_back(std::stod(d));
      else if (spec.type == "int") values.emplace_back(static_cast<std::int64_t>(std::stoll(d)));
      else if (spec.type == "index") values.emplace_back(static_cast<std::int64_t>(std::stoll(d)));
      else if (spec.type == "bool") values.emplace_back(d == "true");
      else values.emplace_back(d);
      continue;
    }
    if (spec.type == "double") {
      values.emplace_back(CheckFinite(L, arg));
    } else if (spec.type == "int") {
      values.emplace_back(static_cast<std::int64_t>(luaL_checkinteger(L, arg)));
    } else if (spec.type == "index") {
      const lua_Integer i = luaL_checkinteger(L, arg);
      luaL_argcheck(L, i >= 1, arg, "positions start at 1");
      values.emplace_back(static_cast<std::int64_t>(i - 1));
    } else if (spec.type == "bool") {
      luaL_checktype(L, arg, LUA_TBOOLEAN);
      values.emplace_back(static_cast<bool>(lua_toboolean(L, arg)));
    } else if (spec.type == "string") {
      values.emplace_back(std::string(luaL_checkstring(L, arg)));
    } else {
      Context::Of(L).NoteLogicError();
      luaL_error(L, "argument '%s' is declared of the unknown type '%s'", spec.name.c_str(), spec.type.c_str());
    }
  }
  return values;
}

int PushValues(lua_State* L, const CCI_Utility::Values& values) {
  for (const auto& value : values) {
    if (const bool* v = std::get_if<bool>(&value)) lua_pushboolean(L, *v);
    else if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) lua_pushinteger(L, static_cast<lua_Integer>(*i));
    else if (const double* d = std::get_if<double>(&value)) lua_pushnumber(L, *d);
    else lua_pushstring(L, std::get<std::string>(value).c_str());
  }
  return static_cast<int>(values.size());
}

// Runs a utility's call, its InputError a Lua error naming it ("<a><b><c>: ...", built only
// then).
template <typename F>
CCI_Utility::Values CallUtility(lua_State* L, const char* a, const char* b, const char* c, F&& call) {
  std::string error;
  try {
    return call();
  } catch (const LogicError& e) {
    Context::Of(L).NoteLogicError();
    error = std::string(a) + b + c + ": " + e.what();
  } catch (const std::exception& e) {
    error = std::string(a) + b + c + ": " + e.what();
  }
  luaL_error(L, "%s", error.c_str());
  return {};
}

// An object utility's methods, kept once per utility for the closures that call them (their
// upvalue), freed with the last of them.
constexpr const char* kMethodsMeta = "swarmanoid.utility_methods";
struct MethodsBox {
  std::vector<CCI_Utility::Method>* methods = nullptr;  // owned
};
int MethodsGc(lua_State* L) {
  if (auto* box = static_cast<MethodsBox*>(luaL_testudata(L, 1, kMethodsMeta))) {
    delete box->methods;
    box->methods = nullptr;
  }
  return 0;
}

// Charges (or refunds) what an object holds now; a memory error when it does not fit.
void ChargeUtility(lua_State* L, UtilityBox& box) {
  Context& c = Context::Of(L);
  const std::size_t charge = kUtilityCharge + box.utility->Footprint();
  if (charge > box.charged && !c.Charge(charge - box.charged))
    luaL_error(L, "utility.%s: memory limit of %d MB exceeded", box.name, static_cast<int>(c.GetLimits().memory_bytes >> 20));
  if (charge < box.charged) c.Refund(box.charged - charge);
  box.charged = charge;
}

const PluginRegistry::Entry& UtilityEntry(lua_State* L, const char* name) {
  const auto* entry = Plugins(L, "utility").Find(kUtilityKind, name);
  if (!entry) luaL_error(L, "utility.%s is not registered", name);
  return *entry;
}

// utility.<function>(...): upvalue 1 is the utility's box.
int UtilityFunction(lua_State* L) {
  UtilityBox& box = CheckUtility(L, lua_upvalueindex(1));
  const auto& entry = UtilityEntry(L, box.name);
  const CCI_Utility::Values arguments = Arguments(L, 1, entry.info.parameters);
  return PushValues(L, CallUtility(L, "utility.", box.name, "", [&] { return box.utility->Call(arguments); }));
}

// Makes a userdata box holding a new instance of utility `name`, with `user_values` user values
// (the userdata first: whatever fails below, the collector frees the instance).
UtilityBox& NewUtilityBox(lua_State* L, const std::string& name, int user_values = 0) {
  auto* box = new (lua_newuserdatauv(L, sizeof(UtilityBox), user_values)) UtilityBox{};
  luaL_setmetatable(L, kUtilityMeta);
  name.copy(box->name, sizeof box->name - 1);
  std::string error;
  try {
    box->utility = Plugins(L, "utility").Create<CCI_Utility>(kUtilityKind, name).release();
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!error.empty()) luaL_error(L, "utility.%s: %s", name.c_str(), error.c_str());
  return *box;
}

// utility.<object>(...): upvalue 1 is the utility's name, upvalue 2 its methods table (name ->
// closure), which becomes the object's user value.
int UtilityNew(lua_State* L) {
  const std::string name = lua_tostring(L, lua_upvalueindex(1));
  const auto& entry = UtilityEntry(L, name.c_str());
  const CCI_Utility::Values arguments = Arguments(L, 1, entry.info.parameters);
  UtilityBox& box = NewUtilityBox(L, name, 1);
  lua_pushvalue(L, lua_upvalueindex(2));
  lua_setiuservalue(L, -2, 1);
  CallUtility(L, "utility.", name.c_str(), "", [&] { return box.utility->Call(arguments); });
  ChargeUtility(L, box);
  return 1;
}

// object:<method>(...): upvalue 1 is the utility's MethodsBox, upvalue 2 the method's index.
int UtilityMethod(lua_State* L) {
  UtilityBox& box = CheckUtility(L, 1);
  const auto* methods = static_cast<MethodsBox*>(lua_touserdata(L, lua_upvalueindex(1)))->methods;
  const CCI_Utility::Method& method = (*methods)[static_cast<std::size_t>(lua_tointeger(L, lua_upvalueindex(2)))];
  const CCI_Utility::Values arguments = Arguments(L, 2, method.arguments);
  const CCI_Utility::Values results = CallUtility(L, box.name, ":", method.name.c_str(),
                                                  [&] { return box.utility->CallMethod(method.name, arguments); });
  ChargeUtility(L, box);
  return PushValues(L, results);
}

// object.<key>: its methods, from its user value.
int UtilityIndex(lua_State* L) {
  CheckUtility(L, 1);
  if (lua_getiuservalue(L, 1, 1) != LUA_TTABLE) return 0;
  lua_pushvalue(L, 2);
  lua_rawget(L, -2);
  return 1;
}
// utility.response_threshold(N, beta, k) -> P = N / (N + k^beta) (the thesis's form, fsm.h)
int ResponseThresholdOf(lua_State* L) {
  const ResponseThreshold model{CheckFinite(L, 1), CheckFinite(L, 2)};
  const double k = CheckFinite(L, 3);
  double p = 0.0;
  Checked(L, "", [&] { p = model.Probability(k); });
  lua_pushnumber(L, p);
  return 1;
}
// utility.response_threshold_bonabeau(theta, n, s) -> T = s^n / (s^n + theta^n)
int BonabeauThresholdOf(lua_State* L) {
  const BonabeauThreshold model{CheckFinite(L, 1), CheckFinite(L, 2)};
  const double stimulus = CheckFinite(L, 3);
  double p = 0.0;
  Checked(L, "", [&] { p = model.Probability(stimulus); });
  lua_pushnumber(L, p);
  return 1;
}

int UtilityGc(lua_State* L) {
  auto* box = static_cast<UtilityBox*>(Context::Of(L).TestUserdata(L, 1, Context::Meta::kFilter));
  if (box && box->utility) {
    delete box->utility;
    box->utility = nullptr;
    Context::Of(L).Refund(box->charged);
    box->charged = 0;
  }
  return 0;
}

int UtilityToString(lua_State* L) {
  auto* box = static_cast<UtilityBox*>(Context::Of(L).CheckUserdata(L, 1, Context::Meta::kFilter, "utility"));
  lua_pushfstring(L, "utility %s", box->name);
  return 1;
}

// The `utility` table: normalize_angle, and a closure per registered utility.
void InstallUtilities(lua_State* L) {
  luaL_newmetatable(L, kUtilityMeta);
  Context::Of(L).RegisterMetatable(Context::Meta::kFilter, -1);
  lua_pushcfunction(L, Guarded<UtilityIndex>);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, UtilityGc);
  lua_setfield(L, -2, "__gc");
  lua_pushcfunction(L, Guarded<UtilityToString>);
  lua_setfield(L, -2, "__tostring");
  lua_pushliteral(L, "locked");
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 1);
  luaL_newmetatable(L, kMethodsMeta);
  lua_pushcfunction(L, MethodsGc);
  lua_setfield(L, -2, "__gc");
  lua_pushliteral(L, "locked");
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 1);

  lua_newtable(L);
  lua_pushcfunction(L, Guarded<NormalizeAngle>);
  lua_setfield(L, -2, "normalize_angle");
  lua_pushcfunction(L, Guarded<ResponseThresholdOf>);
  lua_setfield(L, -2, "response_threshold");
  lua_pushcfunction(L, Guarded<BonabeauThresholdOf>);
  lua_setfield(L, -2, "response_threshold_bonabeau");
  if (const PluginRegistry* plugins = RegisteredPlugins(L)) {
    for (const std::string& name : plugins->Names(kUtilityKind)) {
      // A function shares one instance; an object is made by each call, its methods' closures
      // made once here.
      UtilityBox& box = NewUtilityBox(L, name);
      auto methods = std::make_unique<std::vector<CCI_Utility::Method>>(box.utility->Methods());
      if (methods->empty()) {
        lua_pushcclosure(L, Guarded<UtilityFunction>, 1);
        lua_setfield(L, -2, name.c_str());
        continue;
      }
      lua_pop(L, 1);
      lua_pushstring(L, name.c_str());
      lua_createtable(L, 0, static_cast<int>(methods->size()));
      const int table = lua_gettop(L);
      auto* holder = new (lua_newuserdatauv(L, sizeof(MethodsBox), 0)) MethodsBox{};
      luaL_setmetatable(L, kMethodsMeta);
      holder->methods = methods.release();
      const int held = lua_gettop(L);
      for (std::size_t i = 0; i < holder->methods->size(); ++i) {
        lua_pushvalue(L, held);
        lua_pushinteger(L, static_cast<lua_Integer>(i));
        lua_pushcclosure(L, Guarded<UtilityMethod>, 2);
        lua_setfield(L, table, (*holder->methods)[i].name.c_str());
      }
      lua_settop(L, table);
      lua_pushcclosure(L, Guarded<UtilityNew>, 2);
      lua_setfield(L, -2, name.c_str());
    }
  }
  lua_setglobal(L, "utility");
}

// ---- Small globals ----

// color("red") / color("1,2,3") / color(r, g, b) / color{r, g, b} -> its canonical text.
int ColorOf(lua_State* L) {
  if (lua_gettop(L) >= 3) {
    lua_createtable(L, 3, 0);
    for (int i = 1; i <= 3; ++i) {
      lua_pushvalue(L, i);
      lua_rawseti(L, -2, i);
    }
    PushColor(L, CheckColor(L, lua_gettop(L)));
    return 1;
  }
  PushColor(L, CheckColor(L, 1));
  return 1;
}

int BehaviorNames(lua_State* L) {
  const auto names = BehaviorRegistry<CCI_FootBotState>(Plugins(L, "behaviors")).Names();
  lua_createtable(L, static_cast<int>(names.size()), 0);
  for (std::size_t i = 0; i < names.size(); ++i) {
    lua_pushstring(L, names[i].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

void NewMetatable(lua_State* L, const char* name, Context::Meta meta, const luaL_Reg* methods, lua_CFunction gc,
                  lua_CFunction to_string) {
  // Methods in the metatable itself, as the robot states' (see NewStateMetatable).
  luaL_newmetatable(L, name);
  Context::Of(L).RegisterMetatable(meta, -1);
  luaL_setfuncs(L, methods, 0);
  lua_pushvalue(L, -1);
  lua_setfield(L, -2, "__index");
  lua_pushliteral(L, "locked");
  lua_setfield(L, -2, "__metatable");
  if (gc) {
    lua_pushcfunction(L, gc);
    lua_setfield(L, -2, "__gc");
  }
  if (to_string) {
    lua_pushcfunction(L, to_string);
    lua_setfield(L, -2, "__tostring");
  }
  lua_pop(L, 1);
}

}  // namespace

void PushAttributeValue(lua_State* L, const std::string& text) {
  if (lua_stringtonumber(L, text.c_str()) != 0) return;
  if (text == "true" || text == "false") {
    lua_pushboolean(L, text == "true");
    return;
  }
  lua_pushlstring(L, text.data(), text.size());
}

void InstallToolkit(Context& context, const ConfigNode& params, const PluginRegistry* plugins,
                    const std::string& strip_prefix) {
  lua_State* L = context.L();
  *static_cast<const PluginRegistry**>(lua_newuserdatauv(L, sizeof plugins, 0)) = plugins;
  lua_setfield(L, LUA_REGISTRYINDEX, kPluginsKey);
  static const luaL_Reg kBehaviorMethods[] = {{"step", Guarded<BehaviorStep>},
                                              {"reset", Guarded<BehaviorReset>},
                                              {"destroy", Guarded<BehaviorDestroy>},
                                              {"name", Guarded<BehaviorName>},
                                              {"state_id", Guarded<BehaviorStateId>},
                                              {"state", Guarded<BehaviorStateName>},
                                              {"parameters", Guarded<BehaviorParameters>},
                                              {"report", Guarded<BehaviorReport>},
                                              {nullptr, nullptr}};
  NewMetatable(L, kBehaviorMeta, Context::Meta::kBehavior, kBehaviorMethods, BehaviorGc, Guarded<BehaviorToString>);
  static const luaL_Reg kFsmMethods[] = {{"input", Guarded<FsmInput>},
                                         {"try_input", Guarded<FsmTryInput>},
                                         {"step", Guarded<FsmStep>},
                                         {"state", Guarded<FsmState>},
                                         {"state_id", Guarded<FsmStateId>},
                                         {"reset", Guarded<FsmReset>},
                                         {"name", Guarded<FsmName>},
                                         {"states", Guarded<FsmStates>},
                                         {nullptr, nullptr}};
  NewMetatable(L, kFsmMeta, Context::Meta::kFsm, kFsmMethods, FsmGc, Guarded<FsmToString>);
  static const luaL_Reg kGlobals[] = {{"behavior", Guarded<NewBehavior>},
                                      {"fsm", Guarded<NewFsm>},
                                      {"color", Guarded<ColorOf>},
                                      {"behaviors", Guarded<BehaviorNames>},
                                      {nullptr, nullptr}};
  lua_pushglobaltable(L);
  luaL_setfuncs(L, kGlobals, 0);
  lua_pop(L, 1);
  lua_getglobal(L, "print");
  lua_setglobal(L, "log");

  InstallUtilities(L);

  lua_newtable(L);
  if (params.Valid()) {
    const std::string head = strip_prefix.empty() ? std::string() : strip_prefix + "_";
    for (const std::string& name : params.AttributeNames()) {
      if (!head.empty() && name.rfind(head, 0) != 0) continue;
      PushAttributeValue(L, params.GetText(name));
      lua_setfield(L, -2, name.substr(head.size()).c_str());
    }
  }
  lua_setglobal(L, "params");
}

}  // namespace swarmanoid::lua
