#pragma once
// The behavioral toolkit in Lua: behaviors and utilities by name, robot-state copies (in
// lua_robot.h), the FSM, and the script's parameters. Behaviors and utilities are those of the
// host's plugin registry (the repository's, user/behaviors/, and lua_behavior): this host
// includes none of them.
//
//   behavior(name [, params])  a registered foot-bot behavior (the repository's, or
//                              "lua_behavior"), its parameters given without their prefix
//                              (CCI_Behavior::ParameterPrefix): behavior("obstacle_avoidance",
//                              {method = "vector", threshold = 0.1}) is exactly the behavior a C++
//                              controller gets from <params obstacle_avoidance_method="vector"
//                              obstacle_avoidance_threshold="0.1">, checked by the behavior's own
//                              Init. b:step([state]), b:reset(), b:report() (CCI_Behavior::Report),
//                              b:state_id(), b:state() (every behavior is an FSM; nil without states)
//   utility.<name>(...)        every registered utility (CCI_Utility): a function, or an object
//                              with methods (utility.filter_vector(alpha, window):filter(x, y));
//                              and utility.normalize_angle(a), utility.response_threshold(N, beta, k),
//                              utility.response_threshold_bonabeau(theta, n, s)
//   fsm{...}                   the toolkit's FSM (common/behavioral_toolkit/fsm.h), with optional
//                              per-state actions and guarded transitions.
//   params                     the <params> attributes (numbers and booleans converted).
//   utility.response_threshold(N, beta, k)            P = N / (N + k^beta) (the thesis's form)
//   utility.response_threshold_bonabeau(theta, n, s)  T = s^n / (s^n + theta^n)
//   log(...), color(...), behaviors()
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/robots/footbot/ci_footbot_state.h"
#include "common/configuration/config_node.h"
#include "common/plugin/plugin.h"
#include "plugins/controllers/lua/lua_context.h"

namespace swarmanoid::lua {

// Sets the toolkit's globals. `params` is the <params> element the script's `params` table is
// read from (invalid: an empty table); `strip_prefix`, when not empty, keeps only the attributes
// "<strip_prefix>_<name>", as `name` (a Lua behavior's own parameters). `plugins` is the host's
// registry (null: behavior() and the registered utilities are unavailable, and say so); it must
// outlive the context.
void InstallToolkit(Context& context, const ConfigNode& params, const PluginRegistry* plugins,
                    const std::string& strip_prefix = {});

// Pushes the Lua value of an attribute's text: a number when it is one, a boolean for
// true/false, else the string.
void PushAttributeValue(lua_State* L, const std::string& text);

}  // namespace swarmanoid::lua
