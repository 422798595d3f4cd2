# The cross build (real_robot/ as its own project, with toolchain/imx31.cmake).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
get_filename_component(SWARMANOID_REPO ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)

set(SWARMANOID_ROBOT footbot CACHE STRING "The robot the executables are for: footbot, handbot or eyebot")
set_property(CACHE SWARMANOID_ROBOT PROPERTY STRINGS footbot handbot eyebot)
set(SWARMANOID_ROBOT_CONTROLLERS "" CACHE STRING "Folders of user/controllers/ to build for the robot")
set(SWARMANOID_DEPS_DIR ${CMAKE_BINARY_DIR}/deps CACHE PATH "Where Debian source packages are fetched")
set(SWARMANOID_TINYXML2_SOURCE_DIR "" CACHE PATH "An unpacked TinyXML2 source (default: fetched from Debian)")

if(SWARMANOID_ROBOT STREQUAL "footbot")
  set(robot_type "foot-bot")
elseif(SWARMANOID_ROBOT STREQUAL "handbot")
  set(robot_type "hand-bot")
elseif(SWARMANOID_ROBOT STREQUAL "eyebot")
  set(robot_type "eye-bot")
else()
  message(FATAL_ERROR "SWARMANOID_ROBOT is '${SWARMANOID_ROBOT}': expected footbot, handbot or eyebot")
endif()

# The same determinism flag as the simulator build: no fused multiply-add contraction (ARMv6
# has none anyway, but the compiler must not assume otherwise).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Eigen: headers only and independent of the architecture: the build machine's copy serves.
find_path(SWARMANOID_EIGEN3_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(NOT SWARMANOID_EIGEN3_INCLUDE_DIR)
  message(FATAL_ERROR "Eigen 3 headers not found in /usr/include/eigen3 (install libeigen3-dev: scripts/setup)")
endif()
add_library(Eigen3::Eigen INTERFACE IMPORTED)
target_include_directories(Eigen3::Eigen SYSTEM INTERFACE ${SWARMANOID_EIGEN3_INCLUDE_DIR})

# TinyXML2: Debian's binary packages ship only a shared library, and the robot's executables are
# static, so it is compiled here from Debian's source package (the same version the build
# machine's libtinyxml2-dev has), fetched by apt under a private configuration (toolchain/
# fetch_debian_source.sh). One file, tinyxml2.cpp.
if(NOT SWARMANOID_TINYXML2_SOURCE_DIR)
  if(NOT EXISTS ${SWARMANOID_DEPS_DIR}/tinyxml2/tinyxml2.cpp)
    execute_process(COMMAND ${CMAKE_CURRENT_LIST_DIR}/../toolchain/fetch_debian_source.sh tinyxml2 ${SWARMANOID_DEPS_DIR}
                    RESULT_VARIABLE fetch_result)
    if(NOT fetch_result EQUAL 0)
      message(FATAL_ERROR "could not fetch Debian's tinyxml2 source package (network?); or pass "
                          "-DSWARMANOID_TINYXML2_SOURCE_DIR=<an unpacked tinyxml2 source>")
    endif()
  endif()
  set(SWARMANOID_TINYXML2_SOURCE_DIR ${SWARMANOID_DEPS_DIR}/tinyxml2)
endif()
add_library(swarmanoid_tinyxml2 STATIC ${SWARMANOID_TINYXML2_SOURCE_DIR}/tinyxml2.cpp)
target_include_directories(swarmanoid_tinyxml2 SYSTEM PUBLIC ${SWARMANOID_TINYXML2_SOURCE_DIR})
target_compile_options(swarmanoid_tinyxml2 PRIVATE -w)
add_library(tinyxml2::tinyxml2 ALIAS swarmanoid_tinyxml2)

# common/ and the behavior repository, exactly as the simulator build compiles them, but static.
set(SWARMANOID_STATIC_COMMON ON)
add_subdirectory(${SWARMANOID_REPO}/common common)
target_include_directories(swarmanoid_common PUBLIC ${SWARMANOID_REPO})
if(EXISTS ${SWARMANOID_REPO}/user/behaviors/CMakeLists.txt)
  add_subdirectory(${SWARMANOID_REPO}/user/behaviors behaviors)
endif()

add_library(swarmanoid_robot_runtime STATIC ${SWARMANOID_ROBOT_RUNTIME_SOURCES})
target_link_libraries(swarmanoid_robot_runtime PUBLIC swarmanoid_common)
target_compile_definitions(swarmanoid_robot_runtime PRIVATE SWARMANOID_ROBOT_TYPE="${robot_type}")

# Where this board's maths library differs from the build machine's (the HIL test compares).
add_executable(swarmanoid_libm_probe ${CMAKE_CURRENT_LIST_DIR}/../tools/libm_probe.cpp)
target_link_libraries(swarmanoid_libm_probe PRIVATE swarmanoid_common)

# A controller's own CMakeLists.txt calls swarmanoid_add_controller(NAME sources...), as in the
# simulator build; here it makes the static executable NAME_robot: the controller's sources,
# the registration list (plugin_list.cpp, plugin_entry.cpp), the runtime's main. The sources are compiled into
# the executable itself, so the linker keeps their registration objects (no archive to drop
# them from). Target NAME, so that the controller's target_link_libraries(NAME ...) applies.
# The behavior repository's registrations are compiled in as well, so that root_behavior="..."
# finds the repository's behaviors on the robot as in the simulator.
function(swarmanoid_add_controller name)
  add_executable(${name} ${ARGN} ${SWARMANOID_REPO}/common/plugin/plugin_entry.cpp
                 ${SWARMANOID_REPO}/common/plugin/plugin_list.cpp ${SWARMANOID_ROBOT_MAIN})
  target_link_libraries(${name} PRIVATE swarmanoid_robot_runtime swarmanoid_common)
  if(TARGET swarmanoid_behaviors)
    target_sources(${name} PRIVATE ${SWARMANOID_BEHAVIOR_REGISTRATIONS})
    target_link_libraries(${name} PRIVATE swarmanoid_behaviors)
  endif()
  set_target_properties(${name} PROPERTIES OUTPUT_NAME ${name}_robot)
endfunction()

foreach(controller IN LISTS SWARMANOID_ROBOT_CONTROLLERS)
  if(NOT EXISTS ${SWARMANOID_REPO}/user/controllers/${controller}/CMakeLists.txt)
    file(GLOB known RELATIVE ${SWARMANOID_REPO}/user/controllers ${SWARMANOID_REPO}/user/controllers/*)
    message(FATAL_ERROR "no controller folder user/controllers/${controller}/ with a CMakeLists.txt (there are: ${known})")
  endif()
  add_subdirectory(${SWARMANOID_REPO}/user/controllers/${controller} controllers/${controller})
endforeach()
