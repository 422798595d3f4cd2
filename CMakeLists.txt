cmake_minimum_required(VERSION 3.25)
project(swarmanoid VERSION 0.1.0 DESCRIPTION "A simulator and controller toolkit for heterogeneous robot swarms" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWARMANOID_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SWARMANOID_TSAN "Build with ThreadSanitizer (the threaded tick loop)" OFF)
option(SWARMANOID_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; with ASan and UBSan)" OFF)
option(SWARMANOID_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})

# Determinism: no fused multiply-add contraction, so that results do not depend on the compiler's
# choice (and match the robot build).
# Designated initializers (plugin records) leave fields out on purpose: no warning for that.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off)
if(SWARMANOID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SWARMANOID_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(SWARMANOID_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SWARMANOID_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything carries the fuzzer's coverage instrumentation and the sanitizers; only the fuzz
  # targets link libFuzzer itself (tests/fuzz/CMakeLists.txt). ODR indicators: every library has
  # a weak copy of the typeinfo names of classes without a key function, the dynamic linker
  # picks one, and ASan must register each library's own copy, not the one picked.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -fsanitize-address-use-odr-indicator)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(Threads REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Every plugin and user controller library lands here; the simulator searches it.
set(SWARMANOID_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/swarmanoid)
set(SWARMANOID_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_PREFIX}/lib/swarmanoid)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

include(cmake/swarmanoid.cmake)

add_subdirectory(common)
add_subdirectory(simulator)
add_subdirectory(plugins)
add_subdirectory(user)
add_subdirectory(real_robot)

# One target that builds every plugin and controller library (integration tests depend on it).
get_property(swarmanoid_modules GLOBAL PROPERTY SWARMANOID_MODULES)
add_custom_target(swarmanoid_all_plugins DEPENDS ${swarmanoid_modules})
# The simulator: the command and every library it loads (plugins, the behavior repository, the
# controllers and loop functions of user/); no tests, no ARM build. What scripts/demo and
# scripts/build --sim build.
add_custom_target(swarmanoid_sim)
add_dependencies(swarmanoid_sim swarmanoid swarmanoid_all_plugins)

if(SWARMANOID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
