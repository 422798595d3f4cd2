#include "plugins/controllers/lua/lua_context.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "common/behavioral_toolkit/ci_robot_state.h"
#include "common/logging/log.h"
#include "plugins/controllers/lua/lua_robot.h"
#include "common/utility/process_budget.h"

namespace swarmanoid::lua {
namespace {

// The hook fires every kHookPeriod instructions: a finer period costs more, a coarser one lets a
// runaway script overshoot the limit by more.
constexpr int kHookPeriod = 1000;

// Bytes a context takes from the process budget at a time (and keeps at most this much spare).
constexpr std::size_t kReserveChunk = 64 * 1024;

// A host call that runs longer than this (s) is stuck in Lua's C library: the watchdog ends the
// process. SWARMANOID_LUA_WATCHDOG_S overrides it.
constexpr double kWatchdogSeconds = 60.0;

// The error value that carries a stop through the sandbox's protected calls: a light userdata
// (raising it allocates nothing, which matters when memory is what ran out).
int g_stop_marker;

// The message Lua gives every memory error.
constexpr const char* kLuaMemoryMessage = "not enough memory";

// --- The watchdog --------------------------------------------------------------------------------
// One slot per thread that calls into Lua: when its host call started (0: none running) and
// whose it is. A thread checks the slots a few times a second.
struct WatchSlot {
  std::atomic<std::int64_t> since_ns{0};
  std::atomic<const Context*> context{nullptr};
  std::atomic<const char*> phase{nullptr};
};

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

class Watchdog {
 public:
  // Never destroyed: its thread runs until the process ends.
  static Watchdog& Get() {
    static Watchdog* watchdog = new Watchdog();
    return *watchdog;
  }
  WatchSlot& ThreadSlot() {
    thread_local WatchSlot* slot = nullptr;
    if (!slot) {
      std::lock_guard<std::mutex> lock(mutex_);
      slots_.push_back(std::make_unique<WatchSlot>());
      slot = slots_.back().get();
    }
    return *slot;
  }

 private:
  Watchdog() : limit_s_(ReadLimit()) {
    std::thread([this] { Watch(); }).detach();
  }
  static double ReadLimit() {
    const char* text = std::getenv("SWARMANOID_LUA_WATCHDOG_S");
    if (!text || !*text) return kWatchdogSeconds;
    char* end = nullptr;
    const double s = std::strtod(text, &end);
    return (*end == '\0' && s > 0) ? s : kWatchdogSeconds;
  }
  void Watch() {
    const auto limit_ns = static_cast<std::int64_t>(limit_s_ * 1e9);
    for (;;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(limit_s_ < 5 ? 50 : 250));
      const std::int64_t now = NowNs();
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& slot : slots_) {
        const std::int64_t since = slot->since_ns.load();
        if (since != 0 && now - since > limit_ns) Expire(*slot, since, now);
      }
    }
  }
  // The call is stuck in C code, where no hook reaches: nothing short of ending the process
  // stops it. Earlier outputs stay as they were (simulator/output_folder.h).
  void Expire(const WatchSlot& slot, std::int64_t since, std::int64_t now) {
    const Context* c = slot.context.load();
    const char* phase = slot.phase.load();
    std::string who = c ? "robot " + c->RobotId() + " (" + (c->ScriptPath().empty() ? "script" : c->ScriptPath()) + ")"
                        : "a Lua script";
    if (slot.since_ns.load() != since) return;  // it returned after all
    std::fprintf(stderr,
                 "swarmanoid: error: %s: a call into the script (%s) has run for %.0f s without returning, inside "
                 "a function of Lua's library that the instruction limit cannot interrupt (a string pattern that "
                 "backtracks for ever?); the run is stopped\n",
                 who.c_str(), phase ? phase : "script", static_cast<double>(now - since) / 1e9);
    std::fflush(stderr);
    _exit(1);
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<WatchSlot>> slots_;
  double limit_s_;
};

// Marks this thread's slot busy for the length of a host call.
struct WatchScope {
  WatchScope(const Context* c, const char* phase) : slot(Watchdog::Get().ThreadSlot()) {
    slot.context.store(c);
    slot.phase.store(phase);
    slot.since_ns.store(NowNs());
  }
  ~WatchScope() { slot.since_ns.store(0); }
  WatchSlot& slot;
};

// The status a protected call's failure stands for: Lua's memory error also arrives as a runtime
// error whose value is its message (through coroutine.wrap, or as load's second result).
int EffectiveStatus(lua_State* L, int status, int index) {
  if (status == LUA_OK || status == LUA_YIELD) return status;
  const char* text = lua_type(L, index) == LUA_TSTRING ? lua_tostring(L, index) : nullptr;
  return text && std::strcmp(text, kLuaMemoryMessage) == 0 ? LUA_ERRMEM : status;
}

// The calls into Lua running on this thread, innermost last: how deep scripts nest, and which
// context a new one (a Lua behavior started by a script) draws its budget from.
thread_local int t_call_depth = 0;
thread_local Context* t_running = nullptr;
struct CallScope {
  explicit CallScope(Context* c) : previous(t_running) {
    ++t_call_depth;
    t_running = c;
  }
  ~CallScope() {
    --t_call_depth;
    t_running = previous;
  }
  Context* previous;
};

// The error object as text: the message, or what its __tostring says, or its type. A stop is
// passed on as it is (the host reads its message from the context).
int MessageHandler(lua_State* L) {
  if (lua_type(L, 1) == LUA_TSTRING || Context::Of(L).Stopped()) return 1;
  if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
  // Where it was raised, as Lua says for string messages: the first Lua function up the stack
  // (level 1 is error() itself when the script called it).
  int level = 1;
  for (lua_Debug ar; level <= 3 && lua_getstack(L, level, &ar); ++level) {
    lua_getinfo(L, "l", &ar);
    if (ar.currentline > 0) break;
  }
  luaL_where(L, level);
  lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  lua_concat(L, 2);
  return 1;
}

// print(...): the arguments, tostring'ed and separated by tabs, to the log at info level.
int Print(lua_State* L) {
  const int n = lua_gettop(L);
  std::string line;
  for (int i = 1; i <= n; ++i) {
    if (i > 1) line += '\t';
    line += luaL_tolstring(L, i, nullptr);
    lua_pop(L, 1);
  }
  // Robots step on worker threads, whose log prefix nobody set: name the robot.
  const std::string previous = Log::ThreadPrefix();
  Log::SetThreadPrefix(Context::Of(L).RobotId());
  LogInfo() << line;
  Log::SetThreadPrefix(previous);
  return 0;
}

// load(chunk [, name [, mode [, env]]]) accepting text chunks only: binary chunks can crash the
// VM on purpose.
int TextLoad(lua_State* L) {
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushvalue(L, 1);
  if (n >= 2)
    lua_pushvalue(L, 2);
  else
    lua_pushnil(L);
  lua_pushliteral(L, "t");
  // env keeps its meaning: absent means the globals, an explicit nil means none.
  if (n >= 4) lua_pushvalue(L, 4);
  lua_call(L, n >= 4 ? 4 : 3, LUA_MULTRET);
  // A reader function runs protected: a stop inside it must not end as load's error result.
  const int results = lua_gettop(L) - n;
  const bool failed = results >= 1 && lua_isnil(L, n + 1);
  RaiseIfStopped(L, failed ? EffectiveStatus(L, LUA_ERRRUN, n + 2) : LUA_OK);
  return results;
}

// collectgarbage limited to what cannot hurt: "collect", "count", "step", "isrunning".
int CollectGarbage(lua_State* L) {
  const char* option = luaL_optstring(L, 1, "collect");
  const std::string o = option;
  if (o != "collect" && o != "count" && o != "step" && o != "isrunning")
    return luaL_error(L, "collectgarbage(\"%s\") is not available to robot scripts", option);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// math.random on the robot's stream: random() in [0, 1), random(m) in [1, m], random(m, n) in
// [m, n], as in standard Lua.
int MathRandom(lua_State* L) {
  Context& c = Context::Of(L);
  if (!c.Current()) return luaL_error(L, "math.random: no robot state yet (call it from step or init)");
  RandomStream& random = c.Current()->Random();
  switch (lua_gettop(L)) {
    case 0: lua_pushnumber(L, random.Uniform01()); return 1;
    case 1: {
      const lua_Integer m = luaL_checkinteger(L, 1);
      luaL_argcheck(L, m >= 1, 1, "interval is empty");
      lua_pushinteger(L, static_cast<lua_Integer>(random.UniformInt(1, m)));
      return 1;
    }
    case 2: {
      const lua_Integer low = luaL_checkinteger(L, 1), high = luaL_checkinteger(L, 2);
      luaL_argcheck(L, low <= high, 2, "interval is empty");
      lua_pushinteger(L, static_cast<lua_Integer>(random.UniformInt(low, high)));
      return 1;
    }
    default: return luaL_error(L, "math.random: wrong number of arguments");
  }
}

int MathRandomSeed(lua_State* L) {
  return luaL_error(L, "math.randomseed is not available: random numbers come from the robot's "
                       "stream, seeded by the experiment's random_seed");
}

// The trampoline of Context::CallIfDefined: argument 1 is the global's name, the others its
// arguments. Protected: interning the name allocates.
int CallNamed(lua_State* L) {
  const char* name = static_cast<const char*>(lua_touserdata(L, 1));
  lua_remove(L, 1);
  // A raw lookup: a script's own _G metatable (a "strict" mode) is not asked about our hooks.
  lua_pushglobaltable(L);
  lua_pushstring(L, name);
  const int type = lua_rawget(L, -2);
  lua_remove(L, -2);
  if (type != LUA_TFUNCTION) return 0;
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 0);
  return 0;
}

// The trampoline of Context::Run: argument 1 is the body.
int RunBody(lua_State* L) {
  const auto& body = *static_cast<const std::function<void()>*>(lua_touserdata(L, 1));
  lua_settop(L, 0);
  std::string message;
  try {
    body();
    return 0;
  } catch (const LogicError& e) {
    Context::Of(L).NoteLogicError();
    message = e.what();
  } catch (const std::exception& e) {
    message = e.what();
  }
  return luaL_error(L, "%s", message.c_str());
}

// pcall and xpcall as the base library has them, but a stop (a limit reached) goes on past
// them: the script cannot catch it.
int FinishProtectedCall(lua_State* L, int status, lua_KContext extra) {
  if (status != LUA_OK && status != LUA_YIELD) {
    RaiseIfStopped(L, EffectiveStatus(L, status, -1));
    lua_pushboolean(L, 0);
    lua_pushvalue(L, -2);
    return 2;
  }
  RaiseIfStopped(L, LUA_OK);
  return lua_gettop(L) - static_cast<int>(extra);
}

int ProtectedCallFunction(lua_State* L) {
  luaL_checkany(L, 1);
  lua_pushboolean(L, 1);
  lua_insert(L, 1);
  const int status = lua_pcallk(L, lua_gettop(L) - 2, LUA_MULTRET, 0, 0, FinishProtectedCall);
  return FinishProtectedCall(L, status, 0);
}

// xpcall's message handler stands in front of the script's: the script's runs for errors, not
// for a stop. (An error raised by the instruction hook reaches the handler with hooks off: a
// script's handler run then could loop for ever.)
int GuardedMessageHandler(lua_State* L) {
  if (Context::Of(L).Stopped()) return 1;
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

int ProtectedCallWithHandler(lua_State* L) {
  const int n = lua_gettop(L);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_pushvalue(L, 2);
  lua_pushcclosure(L, GuardedMessageHandler, 1);
  lua_replace(L, 2);
  lua_pushboolean(L, 1);
  lua_pushvalue(L, 1);
  lua_rotate(L, 3, 2);
  const int status = lua_pcallk(L, n - 2, LUA_MULTRET, 2, 2, FinishProtectedCall);
  return FinishProtectedCall(L, status, 2);
}

// coroutine.resume and coroutine.close, whose false results may hide a stop.
int Resume(lua_State* L) {
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  const bool failed = lua_gettop(L) >= 1 && lua_type(L, 1) == LUA_TBOOLEAN && !lua_toboolean(L, 1);
  RaiseIfStopped(L, failed ? EffectiveStatus(L, LUA_ERRRUN, 2) : LUA_OK);
  return lua_gettop(L);
}

// setmetatable refusing __gc: Lua runs finalizers with hooks off and ignores their errors, so
// nothing could stop one that loops or allocates for ever.
int SetMetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const bool finalizer = lua_rawget(L, 2) != LUA_TNIL;
    lua_pop(L, 1);
    if (finalizer)
      return luaL_error(L, "setmetatable: __gc finalizers are not available to robot scripts (Lua runs them "
                           "outside the instruction limit)");
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

}  // namespace

void RaiseIfStopped(lua_State* L, int status) {
  Context& c = Context::Of(L);
  Context& b = *c.budget_;
  if (!b.stopped_ && status == LUA_ERRMEM && b.memory_refused_) c.Stop(c.MemoryLimitMessage(c.phase_));
  if (!b.stopped_) return;
  // Every instruction from now on raises it again, until the host's call returns.
  lua_sethook(L, &Context::CountHook, LUA_MASKCOUNT, 1);
  lua_pushlightuserdata(L, &g_stop_marker);
  lua_error(L);
}


std::string ResolveScript(const std::string& path, const std::string& relative_to) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw InputError("the script path is empty");
  if (fs::is_regular_file(path, ec)) return path;
  const fs::path folder = fs::path(relative_to).parent_path();
  if (fs::path(path).is_relative() && !folder.empty()) {
    const fs::path there = folder / path;
    if (fs::is_regular_file(there, ec)) return there.string();
    throw InputError("cannot find the script '" + path + "' (tried " + (fs::current_path(ec) / path).string() +
                     " and " + there.string() + ")");
  }
  throw InputError("cannot find the script '" + path + "' (tried " + (fs::current_path(ec) / path).string() + ")");
}

int Context::CallDepth() { return t_call_depth; }

std::string NumberText(lua_State* L, int index) {
  char buffer[64];
  if (lua_isinteger(L, index))
    std::snprintf(buffer, sizeof buffer, "%" PRId64, static_cast<std::int64_t>(lua_tointeger(L, index)));
  else
    std::snprintf(buffer, sizeof buffer, "%.17g", static_cast<double>(lua_tonumber(L, index)));
  return buffer;
}

Context::Context(const RobotBinding& kind, std::string robot_id, Limits limits)
    : kind_(&kind), robot_id_(std::move(robot_id)), limits_(limits) {
  // Started from inside a script's call: that script's budget pays for this one too.
  if (t_running) budget_ = t_running->budget_;
  L_ = lua_newstate(&Context::Allocate, this);
  if (!L_) throw InputError("robot " + robot_id_ + ": cannot create a Lua state (out of memory)");
  *static_cast<Context**>(lua_getextraspace(L_)) = this;
  // The host's slots at the bottom of the main stack (kHandlerSlot ...): what every call from
  // the host needs, without a registry or string lookup per tick.
  lua_settop(L_, 0);
  lua_pushcfunction(L_, MessageHandler);
  lua_pushglobaltable(L_);
  lua_pushnil(L_);  // robot.state, once InstallRobot made it (see Run)
  try {
    // Interning "step" and opening the libraries allocate: protected, as everything else.
    lua_pushcfunction(L_, [](lua_State* L) {
      lua_pushliteral(L, "step");
      return 1;
    });
    ProtectedCall(0, 1, "set-up");  // the result lands in kStepNameSlot
    lua_pushcfunction(L_, [](lua_State* L) {
      Context& c = Context::Of(L);
      c.OpenSandbox();
      lua_newtable(L);
      c.cached_fields_ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
      return 0;
    });
    ProtectedCall(0, 0, "set-up");
  } catch (...) {
    lua_close(L_);
    throw;
  }
  if (limits_.instructions_per_call > 0) lua_sethook(L_, &Context::CountHook, LUA_MASKCOUNT, kHookPeriod);
}

Context::~Context() {
  if (L_) lua_close(L_);
  if (budget_ == this && reserved_ > 0) ProcessBudget::Give(reserved_);
}

bool Context::Reserve(std::size_t bytes_in_use) {
  if (bytes_in_use <= reserved_) return true;
  const std::size_t more = (bytes_in_use - reserved_ + kReserveChunk - 1) / kReserveChunk * kReserveChunk;
  if (!ProcessBudget::Take(more)) return false;
  reserved_ += more;
  return true;
}

void Context::Unreserve() {
  // Keeps up to two chunks spare, so that a script allocating and freeing around a boundary
  // does not take and give back on every call.
  if (reserved_ <= memory_used_ + 2 * kReserveChunk) return;
  const std::size_t give = (reserved_ - memory_used_ - kReserveChunk) / kReserveChunk * kReserveChunk;
  ProcessBudget::Give(give);
  reserved_ -= give;
}

void* Context::Allocate(void* ud, void* ptr, std::size_t old_size, std::size_t new_size) {
  Context* c = static_cast<Context*>(ud)->budget_;
  // With ptr null, old_size is the kind of object Lua is about to make, not a size.
  const std::size_t old_bytes = ptr ? old_size : 0;
  if (new_size == 0) {
    std::free(ptr);
    c->memory_used_ -= old_bytes;
    c->Unreserve();
    return nullptr;
  }
  if (new_size > old_bytes) {
    const std::size_t used = c->memory_used_ - old_bytes + new_size;
    if (used > c->limits_.memory_bytes) {
      c->memory_refused_ = true;
      return nullptr;
    }
    if (!c->Reserve(used)) {
      c->memory_refused_ = c->process_refused_ = true;
      return nullptr;
    }
  }
  void* p = std::realloc(ptr, new_size);
  if (p) {
    c->memory_used_ = c->memory_used_ - old_bytes + new_size;
    if (new_size < old_bytes) c->Unreserve();
  }
  return p;
}

void Context::CountHook(lua_State* L, lua_Debug*) {
  Context& c = Context::Of(L);
  Context& b = *c.budget_;
  if (!b.stopped_) {
    b.instructions_ += kHookPeriod;
    if (b.instructions_ <= b.limits_.instructions_per_call) return;
    // Level 0 is the function the hook interrupted: the loop's line. (lua_getinfo allocates
    // nothing: the message is built outside Lua.)
    std::string where;
    lua_Debug ar;
    if (lua_getstack(L, 0, &ar) && lua_getinfo(L, "Sl", &ar) && ar.currentline > 0)
      where = std::string(ar.short_src) + ":" + std::to_string(ar.currentline) + ": ";
    c.Stop(where + "script exceeded " + std::to_string(b.limits_.instructions_per_call) + " instructions in " +
           c.phase_);
  }
  lua_sethook(L, &Context::CountHook, LUA_MASKCOUNT, 1);
  lua_pushlightuserdata(L, &g_stop_marker);
  lua_error(L);
}

void Context::Stop(std::string message) {
  Context& b = *budget_;
  if (b.stopped_) return;
  // The message names the script, wherever the loop was (a chunk made by load has its own name).
  const std::string script = script_path_.empty() ? b.script_path_ : script_path_;
  if (!script.empty() && message.find(script) == std::string::npos) message = script + ": " + message;
  b.stopped_ = true;
  b.stop_message_ = std::move(message);
}

std::string Context::MemoryLimitMessage(const char* phase) const {
  const Context& b = *budget_;
  const std::string where = script_path_.empty() ? std::string("script") : script_path_;
  if (b.process_refused_)
    return where + ": the memory limit of all Lua scripts together (" + std::to_string(ProcessBudget::Limit() >> 20) +
           " MB) exceeded in " + phase;
  if (b.memory_refused_)
    return where + ": memory limit of " + std::to_string(b.limits_.memory_bytes >> 20) + " MB exceeded in " + phase;
  return where + ": out of memory in " + phase;
}

void Context::OpenSandbox() {
  lua_State* L = L_;
  static const luaL_Reg kLibraries[] = {{LUA_GNAME, luaopen_base},         {LUA_TABLIBNAME, luaopen_table},
                                        {LUA_STRLIBNAME, luaopen_string},  {LUA_MATHLIBNAME, luaopen_math},
                                        {LUA_UTF8LIBNAME, luaopen_utf8},   {LUA_COLIBNAME, luaopen_coroutine}};
  for (const auto& lib : kLibraries) {
    luaL_requiref(L, lib.name, lib.func, 1);
    lua_pop(L, 1);
  }
  // Nothing that reads files, loads bytecode or reaches the process.
  for (const char* name : {"dofile", "loadfile", "warn"}) {
    lua_pushnil(L);
    lua_setglobal(L, name);
  }
  // Protected calls that hand a stop on, and no finalizers (see the header).
  lua_pushcfunction(L, ProtectedCallFunction);
  lua_setglobal(L, "pcall");
  lua_pushcfunction(L, ProtectedCallWithHandler);
  lua_setglobal(L, "xpcall");
  lua_getglobal(L, "setmetatable");
  lua_pushcclosure(L, SetMetatable, 1);
  lua_setglobal(L, "setmetatable");
  lua_getglobal(L, LUA_COLIBNAME);
  for (const char* name : {"resume", "close"}) {
    lua_getfield(L, -1, name);
    lua_pushcclosure(L, Resume, 1);
    lua_setfield(L, -2, name);
  }
  lua_pop(L, 1);
  lua_getglobal(L, "load");
  lua_pushcclosure(L, TextLoad, 1);
  lua_setglobal(L, "load");
  lua_getglobal(L, "collectgarbage");
  lua_pushcclosure(L, CollectGarbage, 1);
  lua_setglobal(L, "collectgarbage");
  lua_pushcfunction(L, Print);
  lua_setglobal(L, "print");
  lua_getglobal(L, LUA_STRLIBNAME);
  lua_pushnil(L);
  lua_setfield(L, -2, "dump");
  lua_pop(L, 1);
  lua_getglobal(L, LUA_MATHLIBNAME);
  lua_pushcfunction(L, MathRandom);
  lua_setfield(L, -2, "random");
  lua_pushcfunction(L, MathRandomSeed);
  lua_setfield(L, -2, "randomseed");
  lua_pop(L, 1);
}

void Context::BeginCall(const char* phase) {
  // A script that reached a limit is stopped for good.
  if (budget_->stopped_) {
    std::string message = budget_->stop_message_;
    if (!robot_id_.empty()) message += " (robot " + robot_id_ + ")";
    throw InputError(message);
  }
  // A call from the host starts a new count; a nested script's call counts with its parent's.
  if (t_call_depth == 0) {
    budget_->instructions_ = 0;
    budget_->memory_refused_ = false;
    budget_->process_refused_ = false;
  }
  logic_error_ = false;
  phase_ = phase;
}

void Context::ProtectedCall(int nargs, int nresults, const char* phase) {
  const int base = lua_gettop(L_) - nargs - 1;
  try {
    BeginCall(phase);
  } catch (...) {
    lua_settop(L_, base);
    throw;
  }
  int status;
  {
    CallScope scope(this);
    if (t_call_depth == 1) {
      WatchScope watch(this, phase);
      status = lua_pcall(L_, nargs, nresults, kHandlerSlot);
    } else {
      status = lua_pcall(L_, nargs, nresults, kHandlerSlot);
    }
  }
  // A memory error from one of our limits stops the script too (it reached the host: nothing
  // caught it, but the next call must not start over).
  if (!budget_->stopped_ && EffectiveStatus(L_, status, -1) == LUA_ERRMEM && budget_->memory_refused_)
    Stop(MemoryLimitMessage(phase));
  if (budget_->stopped_) {
    // Whatever the call returned (a stop is raised again at every protected call, so it ends
    // here), the script is stopped.
    lua_settop(L_, base);
    if (t_call_depth == 0) lua_sethook(L_, &Context::CountHook, LUA_MASKCOUNT, kHookPeriod);
    std::string message = budget_->stop_message_;
    if (!robot_id_.empty()) message += " (robot " + robot_id_ + ")";
    throw InputError(message);
  }
  if (status != LUA_OK) ThrowScriptError(status, phase);
}

void Context::CallStep() {
  lua_pushvalue(L_, kStepNameSlot);
  if (lua_rawget(L_, kGlobalsSlot) != LUA_TFUNCTION) {
    lua_pop(L_, 1);
    return;
  }
  lua_pushvalue(L_, kHandleSlot);
  ProtectedCall(1, 0, "step");
}

void Context::Run(const std::function<void()>& body, const char* phase) {
  lua_pushcfunction(L_, RunBody);
  lua_pushlightuserdata(L_, const_cast<std::function<void()>*>(&body));
  ProtectedCall(1, 0, phase);
  // The body may have made robot.state: keep it in its slot.
  if (current_handle_ref_ != LUA_NOREF) {
    lua_rawgeti(L_, LUA_REGISTRYINDEX, current_handle_ref_);
    lua_replace(L_, kHandleSlot);
  }
}

void Context::ThrowScriptError(int status, const char* phase) {
  std::string message;
  if (status == LUA_ERRMEM) {
    message = MemoryLimitMessage(phase);
  } else if (status == LUA_ERRRUN || status == LUA_ERRSYNTAX || status == LUA_ERRERR || status == LUA_ERRFILE) {
    const char* text = lua_type(L_, -1) == LUA_TSTRING ? lua_tostring(L_, -1) : nullptr;
    message = text ? text : "(error object is not a string)";
  } else {
    // A C++ exception crossed Lua without a Guarded wrapper: a bug of the bindings.
    lua_settop(L_, kFirstFreeSlot - 1);
    throw LogicError("robot " + robot_id_ + ": an unguarded C++ exception crossed the Lua script in " + phase);
  }
  lua_pop(L_, 1);
  if (!robot_id_.empty()) message += " (robot " + robot_id_ + ")";
  if (logic_error_) throw LogicError(message);
  throw InputError(message);
}

void Context::RunFile(const std::string& path) {
  script_path_ = path;
  BeginCall("load");
  const int status = luaL_loadfilex(L_, path.c_str(), "t");
  if (status != LUA_OK) ThrowScriptError(status, "load");
  ProtectedCall(0, 0, "the main chunk");
}

void Context::RunString(std::string_view code, const std::string& chunk_name) {
  if (script_path_.empty()) script_path_ = chunk_name;
  BeginCall("load");
  const std::string name = "@" + chunk_name;
  const int status = luaL_loadbufferx(L_, code.data(), code.size(), name.c_str(), "t");
  if (status != LUA_OK) ThrowScriptError(status, "load");
  ProtectedCall(0, 0, "the main chunk");
}

bool Context::HasFunction(const char* name) {
  const bool has = lua_getglobal(L_, name) == LUA_TFUNCTION;
  lua_pop(L_, 1);
  return has;
}

void Context::CallIfDefined(const char* name, int nargs) {
  // The lookup runs protected too (see CallNamed).
  lua_pushcfunction(L_, CallNamed);
  lua_pushlightuserdata(L_, const_cast<char*>(name));
  lua_rotate(L_, -(nargs + 2), 2);
  ProtectedCall(nargs + 1, 0, name);
}

bool Context::Charge(std::size_t bytes) {
  Context& b = *budget_;
  if (b.memory_used_ + bytes > b.limits_.memory_bytes) {
    b.memory_refused_ = true;
    return false;
  }
  if (!b.Reserve(b.memory_used_ + bytes)) {
    b.memory_refused_ = b.process_refused_ = true;
    return false;
  }
  b.memory_used_ += bytes;
  return true;
}

void Context::Refund(std::size_t bytes) {
  Context& b = *budget_;
  b.memory_used_ -= bytes;
  b.Unreserve();
}

void Context::SetCurrent(CCI_RobotState* state) {
  current_ = state;
  if (current_handle_) current_handle_->state = state;
}

void Context::NextGeneration() {
  if (cached_fields_ == 0) return;
  lua_rawgeti(L_, LUA_REGISTRYINDEX, cached_fields_ref_);
  for (int j = 1; j <= 2 * cached_fields_; j += 2) {
    lua_rawgeti(L_, -1, j);      // the table
    lua_rawgeti(L_, -2, j + 1);  // the key
    lua_pushnil(L_);
    lua_rawset(L_, -3);
    lua_pop(L_, 1);
  }
  lua_pop(L_, 1);
  cached_fields_ = 0;
}

void Context::RememberCachedField(lua_State* L, int table_index, int key_index) {
  table_index = lua_absindex(L, table_index);
  key_index = lua_absindex(L, key_index);
  lua_rawgeti(L, LUA_REGISTRYINDEX, cached_fields_ref_);
  lua_pushvalue(L, table_index);
  lua_rawseti(L, -2, 2 * cached_fields_ + 1);
  lua_pushvalue(L, key_index);
  lua_rawseti(L, -2, 2 * cached_fields_ + 2);
  lua_pop(L, 1);
  ++cached_fields_;
}

}  // namespace swarmanoid::lua
