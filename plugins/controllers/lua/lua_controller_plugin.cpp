// The Lua controller host, registered as <lua_controller>, and the Lua behavior, registered as the
// foot-bot behavior "lua_behavior" (here only: the other libraries that link the Lua host, such as
// footbot_lua_sequence, find it in the registry). Open parameters: <params> belongs to the script.
#include "common/behavioral_toolkit/ci_behavior_registry.h"
#include "plugins/controllers/lua/lua_behavior.h"
#include "plugins/controllers/lua/lua_controller.h"

SWARMANOID_REGISTER_CONTROLLER(swarmanoid::lua::LuaController,
                               {.name = "lua_controller",
                                .short_description = "A controller written in Lua 5.4 (script=\"...\")",
                                .long_description =
                                    "Runs a Lua script's init(), step(state), reset() and destroy() for each "
                                    "robot, in a sandboxed Lua state of its own (64 MB, 20 million "
                                    "instructions per call). The script reads the robot table (sensor "
                                    "readings, actuators, the robot's random stream), params (the <params> "
                                    "attributes), and composes the repository's behaviors by name "
                                    "(behavior(\"obstacle_avoidance\", {...})) with state copies and fsm{...}. "
                                    "See docs/lua.md.",
                                .author = "swarmanoid",
                                .parameters = swarmanoid::lua::LuaController::DeclaredParameters(),
                                .open_parameters = true})

SWARMANOID_REGISTER_BEHAVIOR(swarmanoid::lua::LuaBehavior,
                             {.name = "lua_behavior",
                              .short_description = "A foot-bot behavior written in Lua (lua_behavior_script=\"...\")",
                              .long_description =
                                  "Runs a script's init(), step(state), reset() and destroy() as a behavior: as "
                                  "a root behavior, inside a C++ composite, or from another script. Every other "
                                  "lua_behavior_<name> attribute is the script's params.<name>.",
                              .author = "swarmanoid",
                              .open_parameters = true})
