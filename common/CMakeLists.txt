# common/: the common control interface, the behavioral toolkit and portable utilities.
# Depends on the standard library, Eigen and TinyXML2 only: it cross-compiles for the robot.
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Each registering library compiles its own registration list and entry points.
list(FILTER common_sources EXCLUDE REGEX "plugin/plugin_(entry|list)\\.cpp$")
# Development aid: leave folders out of a build (e.g. -DSWARMANOID_COMMON_EXCLUDE=behavioral_toolkit).
if(SWARMANOID_COMMON_EXCLUDE)
  list(FILTER common_sources EXCLUDE REGEX "${SWARMANOID_COMMON_EXCLUDE}")
endif()

if(SWARMANOID_STATIC_COMMON)
  add_library(swarmanoid_common STATIC ${common_sources})
else()
  add_library(swarmanoid_common SHARED ${common_sources})
endif()
target_include_directories(swarmanoid_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmanoid_common PUBLIC Eigen3::Eigen tinyxml2::tinyxml2)
install(TARGETS swarmanoid_common LIBRARY DESTINATION lib ARCHIVE DESTINATION lib)
