# A user's project outside the source tree, built against a swarmanoid build tree: how the test
# of scripts/create_behavior_controller.sh checks that the generated code builds unmodified.
#   cmake -S tests/tools/user_project -B OUT -DSWARMANOID_SOURCE_DIR=... -DSWARMANOID_BINARY_DIR=...
#         -DGENERATED_ROOT=... -DCONTROLLERS="a;b"
cmake_minimum_required(VERSION 3.25)
project(swarmanoid_user_project CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -Werror -ffp-contract=off)

find_package(Eigen3 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
add_library(swarmanoid_common SHARED IMPORTED)
set_target_properties(swarmanoid_common PROPERTIES
  IMPORTED_LOCATION ${SWARMANOID_BINARY_DIR}/lib/libswarmanoid_common.so
  INTERFACE_INCLUDE_DIRECTORIES "${SWARMANOID_SOURCE_DIR};${GENERATED_ROOT}"
  INTERFACE_LINK_LIBRARIES "Eigen3::Eigen;tinyxml2::tinyxml2")
add_library(swarmanoid_behaviors STATIC IMPORTED)
set_target_properties(swarmanoid_behaviors PROPERTIES
  IMPORTED_LOCATION ${SWARMANOID_BINARY_DIR}/user/behaviors/libswarmanoid_behaviors.a
  INTERFACE_LINK_LIBRARIES swarmanoid_common)

set(SWARMANOID_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
include(${SWARMANOID_SOURCE_DIR}/cmake/swarmanoid.cmake)
foreach(controller ${CONTROLLERS})
  add_subdirectory(${GENERATED_ROOT}/user/controllers/${controller} ${controller})
endforeach()
