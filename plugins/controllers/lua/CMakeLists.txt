# lua: controllers and behaviors written in Lua 5.4 (Debian's liblua5.4-dev, found through
# pkg-config; scripts/packages/lua.txt installs it). The Lua built as C++ (lua5.4-c++): its
# errors unwind as C++ exceptions, so the bindings' destructors run.
#
#   swarmanoid_lua_behaviors   static library: the Lua context, the robot tables, the toolkit
#                              bindings, LuaBehavior and LuaController. A C++ behavior controller
#                              links it to use lua_behavior as a sub-behavior.
#   swarmanoid_lua_controller  the core plugin registering <lua_controller> and the behavior
#                              lua_behavior
#   footbot_lua_sequence       a C++ behavior controller (random_walk, then a lua_behavior): the
#                              Lua-behavior-inside-C++ direction, as users would write it
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4-c++)

add_library(swarmanoid_lua_behaviors STATIC
  lua_context.cpp
  lua_robot.cpp
  lua_footbot.cpp
  lua_handbot.cpp
  lua_eyebot.cpp
  lua_toolkit.cpp
  lua_behavior.cpp
  lua_controller.cpp)
# Hidden like the modules it links into, so that it stays private to each of them.
set_target_properties(swarmanoid_lua_behaviors PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Only common/: the behaviors and utilities scripts use are found in the plugin registry.
target_link_libraries(swarmanoid_lua_behaviors PUBLIC swarmanoid_common PkgConfig::LUA tinyxml2::tinyxml2)

swarmanoid_add_plugin(lua_controller lua_controller_plugin.cpp)
target_link_libraries(swarmanoid_lua_controller PRIVATE swarmanoid_lua_behaviors)

swarmanoid_add_controller(footbot_lua_sequence footbot_lua_sequence.cpp)
target_link_libraries(footbot_lua_sequence PRIVATE swarmanoid_lua_behaviors)
