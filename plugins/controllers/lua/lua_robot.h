#pragma once
// The `robot` table of a script and the robot-state userdata, built on the behavioral toolkit's
// robot states, and the registration of each robot's binding.
//
// Everything in `robot` acts on the context's current state (Context::SetCurrent): the
// controller's own state, or, inside a Lua behavior, the state its C++ composite handed over.
// Readings are fields computed on first read and cached until the next snapshot:
//
//   robot.proximity ──__index──> read the snapshot ──rawset──> robot.proximity (a plain field)
//                                                               │
//   next tick: Context::NextGeneration() removes the cached fields ┘
//
// so a step pays only for the readings it looks at, and looks at each one at table speed.
// Fixed-size readings (the 24 proximity sensors, ...) reuse their tables from tick to tick.
//
// Each robot's binding lives in its home, plugins/robots/<robot>/lua_<robot>.cpp, which defines
// it with SWARMANOID_LUA_ROBOT_BINDING(<robot>) { return MakeRobotBinding<CCI_XState>(...); }.
// The Lua host compiles every robot's binding file that the list of robots
// (cmake/robots.cmake) names and finds the bindings by the robot's type: adding a robot edits
// nothing here.
#include <cstddef>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "common/behavioral_toolkit/ci_robot_state.h"
#include "common/control_interface/ci_colored_blob.h"
#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/control_interface/device_table.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "common/utility/color.h"
#include "plugins/controllers/lua/lua_context.h"

namespace swarmanoid::lua {

// ---- Robot bindings ----

struct RobotBinding {
  const char* type = "";                  // "foot-bot": robot.type, messages
  const std::type_info* state_type = nullptr;
  std::string metatable;                  // of its state userdata: "swarmanoid.footbot_state"
  std::vector<std::string> devices;       // the XML names of its devices (its device table)
  std::unique_ptr<CCI_RobotState> (*make_state)(CCI_Controller& controller) = nullptr;
  // Pushes an owned copy of `state` (a block the garbage collector frees).
  void (*push_copy)(lua_State* L, const RobotBinding& binding, const CCI_RobotState& state) = nullptr;
  void (*override_desires)(CCI_RobotState& to, const CCI_RobotState& from) = nullptr;
  void (*clear_desires)(CCI_RobotState& state) = nullptr;
  // Pushes the robot's `robot` table (its devices; the host adds id, type, random, state).
  void (*push_table)(lua_State* L) = nullptr;
  // Pushes the value of reading field `id` of the context's current state.
  int (*read_field)(lua_State* L, Context& context, int id) = nullptr;
  // Methods of the state userdata beyond every state's (copy, override, clear, ...), or null.
  const luaL_Reg* state_methods = nullptr;
};

// Every robot's binding, in the order of the list of robots (the first, the foot-bot, drives a
// controller whose devices are all shared ones).
const std::vector<RobotBinding>& RobotBindings();
// The binding of a robot type ("hand-bot"), null when no robot of that type has one.
const RobotBinding* FindRobotBinding(std::string_view type);
// The binding whose state is TState; LogicError when no robot's is.
template <typename TState>
const RobotBinding& RobotBindingOf() {
  for (const auto& b : RobotBindings())
    if (*b.state_type == typeid(TState)) return b;
  throw LogicError(std::string("no Lua binding for ") + typeid(TState).name());
}

// "a foot-bot", "an eye-bot".
std::string WithArticle(const char* type);
// A Lua error: "this is a hand-bot, not a foot-bot".
[[noreturn]] void ThrowNotA(lua_State* L, const char* is, const char* wanted);

// ---- Robot states in Lua ----

// Pushes a handle on `state` (not owned).
StateBox& PushStateHandle(lua_State* L, const RobotBinding& kind, CCI_RobotState* state);
// Pushes an owned copy of `state` (a ~9 kB block the garbage collector frees).
void PushStateCopy(lua_State* L, const RobotBinding& kind, const CCI_RobotState& state);
// The state at `index`; a Lua error when it is not a robot state of this context's kind or its
// step is over.
CCI_RobotState& CheckState(lua_State* L, int index);

// The context's current state as TState; a Lua error when there is none or it is another
// robot's.
template <typename TState>
TState& CurrentState(lua_State* L) {
  Context& c = Context::Of(L);
  if (*c.Kind().state_type != typeid(TState)) ThrowNotA(L, c.Kind().type, TState::kRobot);
  if (!c.Current()) luaL_error(L, "no robot state here: the robot's readings and actuators are available in step");
  return static_cast<TState&>(*c.Current());
}
// The state at `index` as TState, or (OptStateAs) the current state when that argument is
// absent or nil.
template <typename TState>
TState& CheckStateAs(lua_State* L, int index) {
  Context& c = Context::Of(L);
  if (*c.Kind().state_type != typeid(TState)) ThrowNotA(L, c.Kind().type, TState::kRobot);
  return static_cast<TState&>(CheckState(L, index));
}
template <typename TState>
TState& OptStateAs(lua_State* L, int index) {
  if (lua_isnoneornil(L, index)) return CurrentState<TState>(L);
  return CheckStateAs<TState>(L, index);
}
// For the toolkit, whose repository behaviors are foot-bot behaviors.
inline CCI_FootBotState& CheckFootBotState(lua_State* L, int index) { return CheckStateAs<CCI_FootBotState>(L, index); }
inline CCI_FootBotState& OptFootBotState(lua_State* L, int index) { return OptStateAs<CCI_FootBotState>(L, index); }

// A copy of a TState in a userdata: the box, then the state at its alignment (Eigen members
// may want 16 bytes; Lua guarantees 8).
template <typename TState>
void PushStateCopyAs(lua_State* L, const RobotBinding& kind, const CCI_RobotState& state) {
  const std::size_t size = sizeof(StateBox) + alignof(TState) + sizeof(TState);
  auto* block = static_cast<unsigned char*>(lua_newuserdatauv(L, size, 0));
  auto* box = new (block) StateBox{nullptr, &kind, true};
  void* raw = block + sizeof(StateBox);
  std::size_t space = size - sizeof(StateBox);
  if (!std::align(alignof(TState), sizeof(TState), raw, space)) throw LogicError("state copy: alignment");
  box->state = new (raw) TState(static_cast<const TState&>(state));
  luaL_setmetatable(L, kind.metatable.c_str());
}

// A robot's binding for state type TState (which names its robot and device table), with its
// robot table, its field reader and its extra state methods.
template <typename TState>
RobotBinding MakeRobotBinding(void (*push_table)(lua_State*), int (*read_field)(lua_State*, Context&, int),
                              const luaL_Reg* state_methods = nullptr) {
  RobotBinding b;
  b.type = TState::kRobot;
  b.state_type = &typeid(TState);
  std::string undashed;
  for (const char* c = TState::kRobot; *c; ++c)
    if (*c != '-') undashed += *c;
  b.metatable = "swarmanoid." + undashed + "_state";
  b.devices = DeviceNames<typename TState::Table>();
  b.make_state = [](CCI_Controller& c) -> std::unique_ptr<CCI_RobotState> { return std::make_unique<TState>(c); };
  b.push_copy = &PushStateCopyAs<TState>;
  b.override_desires = [](CCI_RobotState& to, const CCI_RobotState& from) {
    static_cast<TState&>(to).OverrideDesires(static_cast<const TState&>(from));
  };
  b.clear_desires = [](CCI_RobotState& s) { static_cast<TState&>(s).ClearDesires(); };
  b.push_table = push_table;
  b.read_field = read_field;
  b.state_methods = state_methods;
  return b;
}

// In a robot's home: SWARMANOID_LUA_ROBOT_BINDING(footbot) { return MakeRobotBinding<...>(...); }
// (in namespace swarmanoid::lua; the argument is the robot's folder name, as in the list).
#define SWARMANOID_LUA_ROBOT_BINDING(ROBOT) RobotBinding SwarmanoidLuaBinding_##ROBOT()

// ---- Values ----

// A colour: a name or "r,g,b" (Color::Parse), or a table {r, g, b} / {r = .., g = .., b = ..}.
Color CheckColor(lua_State* L, int index);
// The colour's name when it has one, "r,g,b" otherwise (the same text CheckColor reads).
void PushColor(lua_State* L, Color color);

// Sets global `robot` for the context's robot kind, with robot.state the handle on the current
// state (it follows Context::SetCurrent).
void InstallRobot(Context& context);

// ---- For the per-robot binding files ----

// A reading field of a device table: computed by the robot kind's reader on first access.
struct Field {
  const char* name;
  int id;
};
// Pushes a new table holding `functions` (Guarded bindings) and the lazily read `fields`.
void NewDeviceTable(lua_State* L, const luaL_Reg* functions, std::initializer_list<Field> fields);
// Pushes the persistent array of `n` tables kept for field `id` (created on first use).
void PushPersistentArray(lua_State* L, int id, int n);

// Shared pieces of the robot tables.
void PushRandomTable(lua_State* L);
// Pushes an array of range-and-bearing packets as tables.
void PushPackets(lua_State* L, const CCI_RangeAndBearingSensor::Packet* packets, std::size_t n);
void PushBlobs(lua_State* L, const ColoredBlob* blobs, std::size_t n);
// A payload from a table of bytes (1-based, at most kRangeAndBearingPayloadSize).
RangeAndBearingPayload CheckPayload(lua_State* L, int index);
// What robot.positioning holds: the position {x, y, z} (m), the orientation {w, x, y, z}, the
// yaw (rad).
enum class PoseField { kPosition, kOrientation, kYaw };
void PushPose(lua_State* L, const CCI_PositioningSensor::Reading& reading, PoseField field);
// A 1-based index argument in [1, count], returned 0-based.
std::size_t CheckIndex(lua_State* L, int arg, std::size_t count);
// A finite number argument.
double CheckFinite(lua_State* L, int arg);

// rab.send({bytes}) or rab.send(i, byte) on `state` (any robot state with a range-and-bearing
// actuator): what the robot broadcasts from now on.
template <typename TState>
int SendRangeAndBearing(lua_State* L, TState& state) {
  if (lua_istable(L, 1)) {
    state.SetRangeAndBearingData(CheckPayload(L, 1));
    return 0;
  }
  const std::size_t i = CheckIndex(L, 1, kRangeAndBearingPayloadSize);
  const lua_Integer v = luaL_checkinteger(L, 2);
  luaL_argcheck(L, v >= 0 && v <= 255, 2, "a byte is in [0, 255]");
  state.SetRangeAndBearingByte(i, static_cast<std::uint8_t>(v));
  return 0;
}
// Fills persistent array `id` with {value, angle} readings (proximity and light rings). The
// keys are pushed once and set with rawset: no string lookup per reading.
template <typename TReadings>
void PushValueAngle(lua_State* L, int id, const TReadings& readings) {
  PushPersistentArray(L, id, static_cast<int>(readings.size()));
  const int array = lua_gettop(L);
  lua_pushliteral(L, "value");
  lua_pushliteral(L, "angle");
  for (std::size_t i = 0; i < readings.size(); ++i) {
    lua_rawgeti(L, array, static_cast<lua_Integer>(i + 1));
    lua_pushvalue(L, array + 1);
    lua_pushnumber(L, readings[i].value);
    lua_rawset(L, -3);
    lua_pushvalue(L, array + 2);
    lua_pushnumber(L, readings[i].angle.Value());
    lua_rawset(L, -3);
    lua_pop(L, 1);
  }
  lua_settop(L, array);
}
// Fills persistent array `id` with {value, x, y} ground readings (offsets in metres, robot frame).
template <typename TReadings>
void PushGround(lua_State* L, int id, const TReadings& readings) {
  PushPersistentArray(L, id, static_cast<int>(readings.size()));
  const int array = lua_gettop(L);
  lua_pushliteral(L, "value");
  lua_pushliteral(L, "x");
  lua_pushliteral(L, "y");
  for (std::size_t i = 0; i < readings.size(); ++i) {
    lua_rawgeti(L, array, static_cast<lua_Integer>(i + 1));
    const double values[3] = {readings[i].value, readings[i].offset_m.x(), readings[i].offset_m.y()};
    for (int k = 0; k < 3; ++k) {
      lua_pushvalue(L, array + 1 + k);
      lua_pushnumber(L, values[k]);
      lua_rawset(L, -3);
    }
    lua_pop(L, 1);
  }
  lua_settop(L, array);
}
// Pushes distance-scanner readings as an array of {angle = rad, distance = m}.
template <typename TReadings>
void PushScannerReadings(lua_State* L, const TReadings& readings) {
  lua_createtable(L, static_cast<int>(readings.size()), 0);
  lua_Integer i = 0;
  for (const auto& r : readings) {
    lua_createtable(L, 0, 2);
    lua_pushnumber(L, r.angle.Value());
    lua_setfield(L, -2, "angle");
    lua_pushnumber(L, r.distance_m);
    lua_setfield(L, -2, "distance");
    lua_rawseti(L, -2, ++i);
  }
}

}  // namespace swarmanoid::lua
