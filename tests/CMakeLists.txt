find_package(Catch2 3 REQUIRED)
include(Catch)

# Precompiled headers for the test executables: Catch2 and the standard headers nearly every test
# file includes (their parsing was three quarters of a test file's compile time: with them, the
# tests compile about four times faster, which is most of both builds of the gate).
set(SWARMANOID_TEST_PCH
  <catch2/catch_test_macros.hpp> <catch2/catch_approx.hpp> <catch2/matchers/catch_matchers_string.hpp>
  <catch2/matchers/catch_matchers_floating_point.hpp> <algorithm> <cmath> <filesystem> <fstream> <map>
  <memory> <string> <vector>)

# Unit tests: common/ and user/behaviors/ driven by hand-made inputs, no simulator.
file(GLOB_RECURSE unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
list(FILTER unit_sources EXCLUDE REGEX "/unit/simulator/")
if(unit_sources)
  add_executable(unit_tests ${unit_sources})
  target_link_libraries(unit_tests PRIVATE swarmanoid_common Catch2::Catch2WithMain)
  if(TARGET swarmanoid_behaviors)
    # The repository's registrations compiled in, as a robot executable has them.
    target_sources(unit_tests PRIVATE ${SWARMANOID_BEHAVIOR_REGISTRATIONS} ${PROJECT_SOURCE_DIR}/common/plugin/plugin_list.cpp)
    target_link_libraries(unit_tests PRIVATE swarmanoid_behaviors)
  endif()
  target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_precompile_headers(unit_tests PRIVATE ${SWARMANOID_TEST_PCH} "${PROJECT_SOURCE_DIR}/common/configuration/config_node.h")
  catch_discover_tests(unit_tests TEST_PREFIX "unit: " DISCOVERY_MODE PRE_TEST)
endif()

add_subdirectory(plugins)

# Unit tests of the simulator's core pieces (Space and its grids, the media, each engine's rules,
# the build API), on worlds built in code; the plugins they use are the real libraries, found in
# the build tree's plugin folder.
file(GLOB simulator_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/simulator/*.cpp)
if(simulator_unit_sources)
  add_executable(simulator_unit_tests ${simulator_unit_sources})
  target_link_libraries(simulator_unit_tests PRIVATE swarmanoid_simulator Catch2::Catch2WithMain)
  target_include_directories(simulator_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_precompile_headers(simulator_unit_tests PRIVATE ${SWARMANOID_TEST_PCH} "${PROJECT_SOURCE_DIR}/simulator/simulation.h")
  target_compile_definitions(simulator_unit_tests PRIVATE SWARMANOID_TEST_PLUGIN_DIR="${SWARMANOID_TEST_PLUGIN_DIR}")
  add_dependencies(simulator_unit_tests swarmanoid_all_plugins swarmanoid_test_plugins)
  catch_discover_tests(simulator_unit_tests TEST_PREFIX "unit: " DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "SWARMANOID_PLUGIN_PATH=${SWARMANOID_PLUGIN_DIR}")
endif()
# Fuzz targets and their replays (after plugins/: they need SWARMANOID_TEST_PLUGIN_DIR).
add_subdirectory(fuzz)

# A small ARGoS3 project (tests/argos3), built with its own CMakeLists.txt against the ARGoS3
# layer: find_package(ARGoS) finds the layer's package in the build tree. It goes into
# <build>/tests/argos3/build, the folder its experiment files name their libraries in.
if(TARGET argos3core_simulator)
  set(ARGoS_DIR ${CMAKE_BINARY_DIR}/lib/cmake/ARGoS)
  # As its own build would: each library in its folder's build directory.
  set(_library_output ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
  unset(CMAKE_LIBRARY_OUTPUT_DIRECTORY)
  add_subdirectory(argos3 ${CMAKE_CURRENT_BINARY_DIR}/argos3/build)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${_library_output})
  add_custom_target(swarmanoid_argos3_test_project)
  add_dependencies(swarmanoid_argos3_test_project test_walker walk_loop_functions reset_twice swarmanoid_argos3)
endif()

# Integration tests: the simulator core with real plugin .so files and real experiment files.
file(GLOB_RECURSE integration_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/determinism/*.cpp)
if(integration_sources)
  add_executable(integration_tests ${integration_sources})
  target_link_libraries(integration_tests PRIVATE swarmanoid_simulator Catch2::Catch2WithMain)
  target_include_directories(integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_precompile_headers(integration_tests PRIVATE ${SWARMANOID_TEST_PCH} "${PROJECT_SOURCE_DIR}/simulator/simulation.h")
  target_compile_definitions(integration_tests PRIVATE
    SWARMANOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMANOID_BINARY_DIR="${CMAKE_BINARY_DIR}"
    SWARMANOID_CLI="$<TARGET_FILE:swarmanoid>"
    SWARMANOID_TEST_PLUGIN_DIR="${SWARMANOID_TEST_PLUGIN_DIR}")
  # The tests need every plugin and controller built.
  add_dependencies(integration_tests swarmanoid_all_plugins swarmanoid_test_plugins swarmanoid)
  if(TARGET swarmanoid_argos3_test_project)
    add_dependencies(integration_tests swarmanoid_argos3_test_project)
    target_compile_definitions(integration_tests PRIVATE SWARMANOID_ARGOS3_PROJECT_DIR="${CMAKE_CURRENT_BINARY_DIR}/argos3"
      SWARMANOID_ARGOS3_RESET_TWICE="$<TARGET_FILE:reset_twice>")
  endif()
  catch_discover_tests(integration_tests TEST_PREFIX "integration: "
    DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "SWARMANOID_PLUGIN_PATH=${SWARMANOID_PLUGIN_DIR}:${SWARMANOID_TEST_PLUGIN_DIR}")
endif()

# Tools for users, tested as users run them.
add_test(NAME "tools: create_behavior_controller.sh generates code that builds and runs"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/generated_controller_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("tools: create_behavior_controller.sh generates code that builds and runs" PROPERTIES
  ENVIRONMENT "SWARMANOID_PLUGIN_PATH=${SWARMANOID_PLUGIN_DIR}" TIMEOUT 300)
add_test(NAME "tools: batch --slurm runs a job array on a real single-node Slurm"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/slurm_batch_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("tools: batch --slurm runs a job array on a real single-node Slurm" PROPERTIES
  ENVIRONMENT "SWARMANOID_PLUGIN_PATH=${SWARMANOID_PLUGIN_DIR}" TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME "tools: the plot scripts find a Python with matplotlib or say which Python to use"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/plot_python_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("tools: the plot scripts find a Python with matplotlib or say which Python to use" PROPERTIES
  TIMEOUT 120 SKIP_RETURN_CODE 77)
add_test(NAME "docs: docs/reference.md is what swarmanoid query --markdown prints"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/reference_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("docs: docs/reference.md is what swarmanoid query --markdown prints" PROPERTIES TIMEOUT 60)
add_test(NAME "docs: every code block of README.md and docs/ builds, runs or is found in its file"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("docs: every code block of README.md and docs/ builds, runs or is found in its file" PROPERTIES TIMEOUT 300)
add_test(NAME "docs: check_docs.py names the page, the line and the reason of each fault"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("docs: check_docs.py names the page, the line and the reason of each fault" PROPERTIES TIMEOUT 60)
add_test(NAME "tools: scripts/demo's target builds the command and its plugins, no tests, no ARM build"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/demo_target_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties("tools: scripts/demo's target builds the command and its plugins, no tests, no ARM build" PROPERTIES
  TIMEOUT 60 SKIP_RETURN_CODE 77)

# The Python module's tests (pytest from Debian, tests/python/): one ctest test per file, each
# with its own pytest temporary folder under the build.
if(SWARMANOID_PYTHON_EXECUTABLE AND TARGET _swarmanoid)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/pytest)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(python_test ${python_tests})
    get_filename_component(python_test_name ${python_test} NAME_WE)
    add_test(NAME "python: ${python_test_name}"
             COMMAND ${SWARMANOID_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     --basetemp=${CMAKE_BINARY_DIR}/pytest/${python_test_name} ${python_test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties("python: ${python_test_name}" PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${SWARMANOID_PYTHON_MODULE_DIR};PYTHONDONTWRITEBYTECODE=1;SWARMANOID_CLI=$<TARGET_FILE:swarmanoid>;SWARMANOID_SOURCE_DIR=${PROJECT_SOURCE_DIR};SWARMANOID_PLUGIN_PATH=${SWARMANOID_PLUGIN_DIR}:${SWARMANOID_TEST_PLUGIN_DIR}")
  endforeach()
endif()

# The browser viewer: its server with a real WebSocket client, its frames, its recordings
# (their reader fuzzed), and the page in headless chromium.
if(TARGET swarmanoid_webview_server)
  add_subdirectory(webview)
endif()
