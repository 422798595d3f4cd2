# user/behaviors/: the behavior repository, reusable behaviors built on the behavioral toolkit
# (common/behavioral_toolkit/), in two parts:
#
#   swarmanoid_behaviors         a static, position-independent library of the behaviors' code,
#                                which controller modules and the unit tests link to use the
#                                classes directly (#include "user/behaviors/random_walk.h");
#   swarmanoid_behavior_plugin   libswarmanoid_behaviors.so, the plugin library that registers
#                                every behavior and utility by name (behaviors_plugin.cpp): a
#                                core plugin, so root_behavior="..." and Lua's behavior("...")
#                                find them in any experiment. Robot executables compile the same
#                                registrations in (SWARMANOID_BEHAVIOR_REGISTRATIONS).
#
# Parameters: every behavior reads attributes of the controller's <params> element named
# "<prefix>_<parameter>", where the prefix defaults to the behavior's name (random_walk_min_speed,
# obstacle_avoidance_method, go_to_led_color, ...). `swarmanoid query behavior` lists them.
file(GLOB behavior_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(registrations ${CMAKE_CURRENT_SOURCE_DIR}/behaviors_plugin.cpp)
list(REMOVE_ITEM behavior_sources ${registrations})
add_library(swarmanoid_behaviors STATIC ${behavior_sources})
# Hidden like the controller modules it links into, so that it stays private to each of them.
set_target_properties(swarmanoid_behaviors PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(swarmanoid_behaviors PUBLIC swarmanoid_common)
# Includes name the repository path: #include "user/behaviors/random_walk.h".
get_filename_component(swarmanoid_repo_root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
target_include_directories(swarmanoid_behaviors PUBLIC ${swarmanoid_repo_root})
set(SWARMANOID_BEHAVIOR_REGISTRATIONS ${registrations} CACHE INTERNAL "The behavior repository's registrations")

# The plugin library (not in the robot build, which has no plugin modules).
if(COMMAND swarmanoid_add_plugin_module)
  swarmanoid_add_plugin_module(swarmanoid_behavior_plugin ${registrations})
  set_target_properties(swarmanoid_behavior_plugin PROPERTIES OUTPUT_NAME swarmanoid_behaviors)
  target_link_libraries(swarmanoid_behavior_plugin PRIVATE swarmanoid_behaviors)
endif()
