#pragma once
// LuaBehavior: a foot-bot behavior written in Lua, usable wherever a C++ behavior is: as the root
// of a CCI_BehaviorController, as a sub-behavior of a C++ composite (a sequence, a parallel
// combiner), or from another script (behavior("lua_behavior", {script = "..."})).
//
//   C++ composite ──Step(state)──> LuaBehavior ──step(state)──> the script
//                                     │  robot.* acts on that state during the call;
//                                     └─ the state handle goes stale when the step returns
//
// The script defines any of init(), step(state), reset(), destroy(); it sees the `robot` table,
// `params`, and the whole toolkit (behavior, fsm, ...) as a Lua controller does. Each behavior
// has its own Lua state (its own globals), created by Init.
//
// Parameters (prefix "lua_behavior" unless given): script (the file; relative to the working
// directory, then to the folder of the XML file or script that names it), and every other
// "<prefix>_<name>" attribute of <params>, which the script reads as params.<name>.
#include <memory>
#include <string>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "plugins/controllers/lua/lua_context.h"

namespace swarmanoid::lua {

// Registered as the foot-bot behavior "lua_behavior" by the lua_controller plugin library
// (lua_controller_plugin.cpp), so that root_behavior="lua_behavior" and behavior("lua_behavior")
// find it; the script reaches behaviors and utilities through the registry it was made from.
class LuaBehavior : public CCI_Behavior<CCI_FootBotState> {
 public:
  // Scripts starting behaviors that start scripts: at most this deep.
  static constexpr int kMaxNesting = 4;

  // `script`: the file to run; empty: read from the <prefix>_script attribute.
  explicit LuaBehavior(std::string prefix = "lua_behavior", std::string script = {}, Limits limits = {});
  ~LuaBehavior() override;

  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  void Reset() override;
  void Destroy() override;
  // <prefix>_script, and after Init every <prefix>_* attribute the script was given.
  std::vector<ParameterSpec> Parameters() const override;
  std::string ParameterPrefix() const override { return prefix_; }
  const std::string& Prefix() const { return prefix_; }

  // The file actually opened (after Init).
  const std::string& ScriptPath() const { return resolved_; }
  Context* GetContext() { return context_.get(); }

 private:
  std::string Key(const std::string& name) const { return prefix_ + "_" + name; }

  std::string prefix_;
  std::string script_;
  std::string resolved_;
  Limits limits_;
  std::vector<std::string> given_;  // the <prefix>_* attributes passed to the script
  std::unique_ptr<Context> context_;
};

}  // namespace swarmanoid::lua
