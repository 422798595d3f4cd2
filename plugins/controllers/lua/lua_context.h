#pragma once
// lua::Context: one robot's Lua 5.4 state, sandboxed and bounded.
//
//   sandbox      base (without dofile, loadfile; load takes text chunks only), string (without
//                dump), table, math (math.random draws from the robot's stream), utf8, coroutine;
//                no io, os, package/require, debug. print() goes to the log.
//   memory       a capped allocator: past Limits::memory_bytes every allocation fails, which Lua
//                turns into a memory error ("memory limit of 64 MB exceeded"); all scripts of
//                the process together may take at most ProcessBudget::Limit() (1 GiB).
//   time         an instruction-count hook: a call from the host (the main chunk, init, step,
//                reset, destroy) that runs more than Limits::instructions_per_call VM
//                instructions raises "script exceeded N instructions in step".
//   uncatchable  reaching either limit stops the script for good: pcall, xpcall, load,
//                coroutine.resume and coroutine.close hand the failure on instead of returning
//                it, the hook keeps firing (every instruction) until the host's call returns,
//                and the context refuses further calls. Scripts may not set __gc finalizers
//                (Lua runs them with hooks off, so nothing could stop one that loops).
//   watchdog     the last line of defence, for a call into Lua's C library that never returns
//                (a string pattern that backtracks for ever): a host call running longer than
//                kWatchdogSeconds (SWARMANOID_LUA_WATCHDOG_S) ends the process with a message
//                naming the robot and the script.
//
// Every error leaving the context is an InputError (a LogicError when a C++ binding hit one of
// ours) whose message is Lua's "file:line: message" followed by " (robot <id>)".
//
// The bindings (lua_robot.h, lua_toolkit.h) reach the context through lua_getextraspace: no
// globals, no upvalue lookups, one pointer per call. Debian's liblua5.4-c++ is Lua compiled as
// C++: lua_error unwinds with an exception, so C++ destructors in bindings run.
extern "C" {
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>
}

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "common/utility/errors.h"

namespace swarmanoid {
class CCI_RobotState;
class FSM;
}  // namespace swarmanoid

namespace swarmanoid::lua {

// The binding of one kind of robot (lua_robot.h): its robot table, its state's methods. Each
// robot's home defines its own (plugins/robots/<robot>/lua_<robot>.cpp).
struct RobotBinding;
// The robot's type, as its entity ("foot-bot").
const char* RobotKindName(const RobotBinding& kind);

// A robot state as a Lua userdata: a handle on a state of the host (the controller's own, or the
// one a C++ composite hands to a Lua behavior for one step), or an owned copy (state:copy())
// stored in the same block, after this header.
struct StateBox {
  CCI_RobotState* state = nullptr;  // null: a handle used after the step it was valid in
  const RobotBinding* kind = nullptr;
  bool owned = false;
};

// Limits of a context (0 instructions: no limit). A context started from inside another's call
// (a Lua behavior created by a script) shares that one's budget.
struct Limits {
  std::size_t memory_bytes = std::size_t{64} << 20;   // bytes, per robot
  std::uint64_t instructions_per_call = 20'000'000;  // VM instructions per call from the host
};

class Context {
 public:
  Context(const RobotBinding& kind, std::string robot_id, Limits limits = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  lua_State* L() const { return L_; }
  // The context of a state made by this class.
  static Context& Of(lua_State* L) { return **static_cast<Context**>(lua_getextraspace(L)); }

  const RobotBinding& Kind() const { return *kind_; }
  const std::string& RobotId() const { return robot_id_; }
  void SetRobotId(std::string id) { robot_id_ = std::move(id); }
  const Limits& GetLimits() const { return limits_; }
  // Bytes in use by this context and those sharing its budget (the Lua behaviors its script
  // started: they count against its limits, memory and instructions alike).
  std::size_t MemoryInUse() const { return budget_->memory_used_; }
  // The script reached a limit: every call from now on fails with this message.
  bool Stopped() const { return budget_->stopped_; }

  // Loads `path` (text only; a binary chunk is refused) and runs its main chunk. `path` is how
  // messages name the file.
  void RunFile(const std::string& path);
  // The same for a chunk in memory (tests, one-liners); `chunk_name` names it in messages.
  void RunString(std::string_view code, const std::string& chunk_name);
  bool HasFunction(const char* name);
  // Calls the global function `name` with the `nargs` values on top of the stack (popped in any
  // case); does nothing when the script does not define it. Leaves no results.
  void CallIfDefined(const char* name, int nargs);
  // Runs `body` (Lua API calls: building tables, setting globals) under the same protection, so
  // that a memory error inside it is an InputError rather than a panic.
  void Run(const std::function<void()>& body, const char* phase);
  // Calls step(robot.state) if the script defines it: the per-tick call, from the host's slots.
  void CallStep();
  // Calls the function below the `nargs` values on top of the stack, with the same protection;
  // leaves `nresults` results. `phase` names the call in messages ("step").
  void ProtectedCall(int nargs, int nresults, const char* phase);

  // ---- What the bindings act on ----
  // The robot state the `robot` table reads and writes: the controller's own state, or the
  // state a C++ composite hands to a Lua behavior. Null outside a step of a Lua behavior.
  void SetCurrent(CCI_RobotState* state);
  // The handle that follows SetCurrent (the script's robot.state), kept in the registry at
  // `ref`.
  void BindCurrentHandle(StateBox* box, int ref) {
    current_handle_ = box;
    current_handle_ref_ = ref;
    if (box) box->state = current_;
  }
  void PushCurrentHandle(lua_State* L) const { lua_rawgeti(L, LUA_REGISTRYINDEX, current_handle_ref_); }
  CCI_RobotState* Current() const { return current_; }
  // (The typed current state: CurrentState<TState>(L), lua_robot.h.)
  // A new sensor snapshot: the `robot` table's cached readings are dropped (see lua_robot.h).
  void NextGeneration();
  // Records that the table at `table_index` got the cached field whose key is at `key_index`
  // this generation (NextGeneration removes it). `L` is the running thread.
  void RememberCachedField(lua_State* L, int table_index, int key_index);

  // Userdata types, told apart by their metatable (a pointer compare: no registry lookup).
  enum class Meta { kState, kBehavior, kFsm, kFilter, kCount };
  // Records the metatable at `index` as that of `meta`.
  void RegisterMetatable(Meta meta, int index) { metatables_[static_cast<int>(meta)] = lua_topointer(L_, index); }
  // The userdata at `index` when its metatable is that of `meta`, else null.
  void* TestUserdata(lua_State* L, int index, Meta meta) const {
    void* p = lua_touserdata(L, index);
    if (!p || !lua_getmetatable(L, index)) return nullptr;
    const bool same = lua_topointer(L, -1) == metatables_[static_cast<int>(meta)];
    lua_pop(L, 1);
    return same ? p : nullptr;
  }
  // The same, or a Lua error "bad argument #index (<type_name> expected, got ...)".
  void* CheckUserdata(lua_State* L, int index, Meta meta, const char* type_name) const {
    void* p = TestUserdata(L, index, meta);
    if (!p) luaL_typeerror(L, index, type_name);
    return p;
  }

  // Memory the bindings hold outside Lua (a C++ behavior, a machine's states) counts against the
  // budget too. Charge returns false, and charges nothing, when it does not fit.
  bool Charge(std::size_t bytes);
  void Refund(std::size_t bytes);

  // The script's live fsm{} machines, in the order they were made (the controller reports their
  // current states to viewers: CCI_Controller::CurrentStates).
  void AddMachine(const FSM* machine) { machines_.push_back(machine); }
  void RemoveMachine(const FSM* machine) { machines_.erase(std::remove(machines_.begin(), machines_.end(), machine), machines_.end()); }
  const std::vector<const FSM*>& Machines() const { return machines_; }

  // A binding caught a C++ exception: remember its kind for the host's rethrow.
  void NoteLogicError() { logic_error_ = true; }

  // Where the script lives (for paths it names, e.g. a nested lua_behavior's script).
  const std::string& ScriptPath() const { return script_path_; }

  // How many calls into Lua scripts are running on this thread (a Lua behavior created from a
  // script runs inside its parent's call): bounds the nesting of scripts.
  static int CallDepth();

 private:
  std::vector<const FSM*> machines_;
  // The bottom of the main thread's stack belongs to the host: the message handler of every
  // call, the globals, robot.state and the string "step".
  static constexpr int kHandlerSlot = 1, kGlobalsSlot = 2, kHandleSlot = 3, kStepNameSlot = 4,
                       kFirstFreeSlot = 5;

  static void* Allocate(void* ud, void* ptr, std::size_t old_size, std::size_t new_size);
  static void CountHook(lua_State* L, lua_Debug* ar);
  // The protected-call functions of the sandbox (pcall, xpcall, load, coroutine.resume and
  // .close) call this after the call they protect: a stop is raised again, past them.
  friend void RaiseIfStopped(lua_State* L, int status);
  // Stops the script for good (a limit was reached) with `message` ("where: what").
  void Stop(std::string message);
  // Whether an allocation this context's limits refused is why a call failed.
  bool MemoryLimitHit() const { return budget_->memory_refused_; }
  std::string MemoryLimitMessage(const char* phase) const;
  // Takes `bytes` more of the process budget, in chunks; false when they do not fit.
  bool Reserve(std::size_t bytes_in_use);
  void Unreserve();
  void OpenSandbox();
  void BeginCall(const char* phase);
  [[noreturn]] void ThrowScriptError(int status, const char* phase);

  const RobotBinding* kind_;
  std::string robot_id_;
  Limits limits_;
  Context* budget_ = this;  // whose limits this context counts against
  lua_State* L_ = nullptr;
  std::size_t memory_used_ = 0;
  std::size_t reserved_ = 0;     // bytes taken from the process budget (ProcessBudget)
  bool memory_refused_ = false;  // an allocation was refused since the call began
  bool process_refused_ = false; // ... by the process budget (all scripts together)
  bool stopped_ = false;         // a limit was reached: no more calls
  std::string stop_message_;
  std::uint64_t instructions_ = 0;
  const char* phase_ = "load";
  bool logic_error_ = false;
  CCI_RobotState* current_ = nullptr;
  StateBox* current_handle_ = nullptr;
  int current_handle_ref_ = LUA_NOREF;
  const void* metatables_[static_cast<int>(Meta::kCount)] = {};
  int cached_fields_ref_ = LUA_NOREF;  // registry: {t1, k1, t2, k2, ...} filled this generation
  int cached_fields_ = 0;
  std::string script_path_;
};

// A protected call inside the sandbox (pcall, xpcall...) ended with `status`: when the script has
// reached a limit (a stop), raise it again so that it goes on past the call.
void RaiseIfStopped(lua_State* L, int status);

// ---- Helpers for bindings ----

// Wraps a binding so that a C++ exception becomes a Lua error (at the script's line) instead of
// escaping through Lua.
template <lua_CFunction F>
int Guarded(lua_State* L) {
  std::string message;
  try {
    return F(L);
  } catch (const LogicError& e) {
    Context::Of(L).NoteLogicError();
    message = e.what();
  } catch (const std::exception& e) {
    message = e.what();
  }
  return luaL_error(L, "%s", message.c_str());
}

// Formats a number for an XML attribute so that it parses back to the same double.
std::string NumberText(lua_State* L, int index);

// The file to open for a script named `path` in a file whose own path is `relative_to`: `path`
// from the working directory if it exists there, else from `relative_to`'s folder. InputError
// naming both places when neither has it.
std::string ResolveScript(const std::string& path, const std::string& relative_to);

}  // namespace swarmanoid::lua
