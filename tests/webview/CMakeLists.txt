# The viewer's tests: a test executable of its own, the only one that includes Boost.Beast (for
# its WebSocket client).
add_executable(webview_tests server_test.cpp frames_test.cpp recording_test.cpp)
target_link_libraries(webview_tests PRIVATE swarmanoid_webview_server Catch2::Catch2WithMain Threads::Threads)
target_include_directories(webview_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${Boost_INCLUDE_DIRS})
target_compile_definitions(webview_tests PRIVATE SWARMANOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWARMANOID_BINARY_DIR="${CMAKE_BINARY_DIR}" SWARMANOID_CLI="$<TARGET_FILE:swarmanoid>"
  SWARMANOID_TEST_PLUGIN_DIR="${SWARMANOID_TEST_PLUGIN_DIR}")
add_dependencies(webview_tests swarmanoid_all_plugins swarmanoid_test_plugins)
catch_discover_tests(webview_tests TEST_PREFIX "webview: " DISCOVERY_MODE PRE_TEST
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES ENVIRONMENT "SWARMANOID_PLUGIN_PATH=${SWARMANOID_PLUGIN_DIR}:${SWARMANOID_TEST_PLUGIN_DIR}")

# The page in headless chromium (skipped, with the reason, when chromium or puppeteer-core is
# missing). Each takes ~10-20 s.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  foreach(mode live replay)
    set(name "webview: the page in headless chromium (${mode})")
    add_test(NAME ${name}
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs $<TARGET_FILE:swarmanoid> ${PROJECT_SOURCE_DIR} ${mode})
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
      ENVIRONMENT "SWARMANOID_PLUGIN_PATH=${SWARMANOID_PLUGIN_DIR}")
  endforeach()
endif()
