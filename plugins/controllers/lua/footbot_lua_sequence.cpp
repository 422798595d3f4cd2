#include "plugins/controllers/lua/footbot_lua_sequence.h"

// Open parameters: the Lua behavior takes lua_behavior_<name> attributes its script reads; the
// behavior controller checks <params> against what the behaviors declare after their Init.
SWARMANOID_REGISTER_CONTROLLER(swarmanoid::lua::FootBotLuaSequence,
                               {.name = "footbot_lua_sequence_controller",
                                .short_description = "Random walk, then a Lua behavior (C++ sequence)",
                                .long_description =
                                    "A C++ behavior controller whose root is a sequence of the random_walk "
                                    "behavior and a lua_behavior running <params lua_behavior_script>: "
                                    "the script overrides the walk where it writes. Also takes the "
                                    "random_walk_* parameters of the registered random_walk.",
                                .author = "swarmanoid",
                                .parameters = swarmanoid::lua::FootBotLuaSequence::DeclaredParameters(),
                                .open_parameters = true})
