#pragma once
// footbot_lua_sequence — a C++ behavior controller with a Lua sub-behavior: the other direction
// of the Lua binding. Its root is a C++ sequence
//
//   random_walk (C++)  ──then──>  lua_behavior (the script of <params lua_behavior_script>)
//
// so a script can override the random walk where it writes (obstacle avoidance, for instance:
// user/controllers/obstacle_avoidance.lua). <params> takes the random_walk_* parameters, the
// lua_behavior_script and any lua_behavior_<name> the script reads as params.<name>, or
// root_behavior="..." to run another registered behavior (lua_behavior included). random_walk
// comes from the plugin registry (the behavior repository's library), like any behavior named in
// the XML: this library includes nothing of user/.
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "common/behavioral_toolkit/ci_sequence_behavior.h"
#include "plugins/controllers/lua/lua_behavior.h"

namespace swarmanoid::lua {

class FootBotLuaSequence : public CCI_BehaviorController<CCI_FootBotState> {
 public:
  // The registered random_walk's parameters are checked by the behavior controller after Init
  // (open parameters): the record lists the controller's own and the Lua behavior's.
  static std::vector<ParameterSpec> DeclaredParameters() {
    std::vector<ParameterSpec> specs = {
        {kRootBehaviorAttribute, "string", "", "", "a registered behavior to run instead of the sequence"}};
    AppendParameters(specs, LuaBehavior().Parameters());
    return specs;
  }

 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    auto sequence = std::make_unique<CCI_SequenceBehavior<CCI_FootBotState>>("random_walk_then_lua");
    sequence->Add(Behaviors().Create("random_walk"));
    sequence->Add(std::make_unique<LuaBehavior>());
    return sequence;
  }
};

}  // namespace swarmanoid::lua
