#include "plugins/controllers/lua/lua_behavior.h"

#include "plugins/controllers/lua/lua_robot.h"
#include "plugins/controllers/lua/lua_toolkit.h"

namespace swarmanoid::lua {

LuaBehavior::LuaBehavior(std::string prefix, std::string script, Limits limits)
    : CCI_Behavior("lua_behavior"), prefix_(std::move(prefix)), script_(std::move(script)), limits_(limits) {}

LuaBehavior::~LuaBehavior() = default;

void LuaBehavior::Init(const ConfigNode& params) {
  if (Context::CallDepth() >= kMaxNesting)
    throw InputError("lua_behavior: scripts start Lua behaviors more than " + std::to_string(kMaxNesting) +
                     " deep (does a script start itself?)");
  const std::string key = Key("script");
  std::string script = script_;
  if (script.empty()) {
    const std::string message = "a Lua behavior needs its script: " + key + "=\"path/to/behavior.lua\"";
    if (!params.Valid()) throw InputError(message);
    if (!params.Has(key)) params.Fail(message);
    script = params.GetText(key);
  }
  try {
    resolved_ = ResolveScript(script, params.Valid() ? params.File() : std::string());
  } catch (const InputError& e) {
    if (params.Valid() && params.Has(key)) params.Fail(e.what(), key);
    throw;
  }
  given_.clear();
  if (params.Valid())
    for (const auto& name : params.AttributeNames())
      if (name.rfind(Prefix() + "_", 0) == 0 && name != key) given_.push_back(name);

  // A fresh state: Init twice starts the script over.
  context_ = std::make_unique<Context>(RobotBindingOf<CCI_FootBotState>(), std::string(), limits_);
  context_->Run(
      [&] {
        InstallRobot(*context_);
        InstallToolkit(*context_, params, Plugins(), Prefix());
      },
      "set-up");
  context_->RunFile(resolved_);
  context_->CallIfDefined("init", 0);
}

void LuaBehavior::Step(CCI_FootBotState& state) {
  if (!context_) throw LogicError("lua_behavior stepped before Init");
  Context& c = *context_;
  // The robot is known from the first state handed over.
  if (c.RobotId() != state.RobotId()) {
    c.SetRobotId(state.RobotId());
    c.Run(
        [&] {
          lua_State* L = c.L();
          lua_getglobal(L, "robot");
          lua_pushstring(L, c.RobotId().c_str());
          lua_setfield(L, -2, "id");
          lua_pop(L, 1);
        },
        "set-up");
  }
  // The state is valid for this call only: the handle goes stale however the call ends.
  struct Release {
    Context& c;
    ~Release() { c.SetCurrent(nullptr); }
  } release{c};
  c.SetCurrent(&state);
  c.NextGeneration();
  c.CallStep();
}

void LuaBehavior::Reset() {
  // A script stopped at a limit is not called again (the run failed with its message).
  if (context_ && !context_->Stopped()) context_->CallIfDefined("reset", 0);
}

void LuaBehavior::Destroy() {
  if (context_ && !context_->Stopped()) context_->CallIfDefined("destroy", 0);
}

std::vector<ParameterSpec> LuaBehavior::Parameters() const {
  std::vector<ParameterSpec> specs = {
      {Key("script"), "string", script_, "", "the Lua script (init, step(state), reset, destroy)"}};
  for (const auto& name : given_) specs.push_back({name, "string", "", "", "read by the script as params." + name.substr(Prefix().size() + 1)});
  return specs;
}

}  // namespace swarmanoid::lua
