# user/behaviors/: the behavior repository, reusable foot-bot behaviors built on the behavioral
# toolkit (common/behavioral_toolkit/). A static, position-independent library, so that it links
# into controller modules and into the unit tests alike.
#
# Parameters: every behavior reads attributes of the controller's <params> element named
# "<prefix>_<parameter>", where the prefix defaults to the behavior's name (random_walk_min_speed,
# obstacle_avoidance_method, go_to_led_color, ...). See README.md for the full list.
file(GLOB behavior_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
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
