# Libraries used only by the tests, built as real .so files into their own folder (not the
# plugin folder users see): a controller that throws, a library that is not a plugin, a plugin
# of another ABI version, a controller that drives at fixed wheel speeds.
set(test_plugin_dir ${CMAKE_BINARY_DIR}/tests/plugins)
set(SWARMANOID_TEST_PLUGIN_DIR ${test_plugin_dir} PARENT_SCOPE)

foreach(name test_controllers)
  swarmanoid_add_controller(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})
endforeach()

add_library(not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir} PREFIX "lib")

add_library(wrong_abi MODULE wrong_abi.cpp)
set_target_properties(wrong_abi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir} PREFIX "lib")
target_link_libraries(wrong_abi PRIVATE swarmanoid_common)

# Loop functions for the reliability tests and scripts/soak (they see the simulator, as a core
# plugin does; not named libswarmanoid_* so that they are loaded only when an XML names them).
add_library(test_loop_functions MODULE test_loop_functions.cpp)
_swarmanoid_module(test_loop_functions)
target_link_libraries(test_loop_functions PRIVATE swarmanoid_simulator)
set_target_properties(test_loop_functions PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})

add_custom_target(swarmanoid_test_plugins DEPENDS test_controllers test_loop_functions not_a_plugin wrong_abi)

# Loop functions with results, for the batch tests.
add_library(batch_loop_functions MODULE batch_loop_functions.cpp)
_swarmanoid_module(batch_loop_functions)
target_link_libraries(batch_loop_functions PRIVATE swarmanoid_simulator)
set_target_properties(batch_loop_functions PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})
add_dependencies(swarmanoid_test_plugins batch_loop_functions)

# A medium only a plugin provides. Named like a core plugin, so that the simulator loads it from
# the test plugin folder at start, as it loads the core's.
add_library(swarmanoid_test_medium MODULE test_medium.cpp)
_swarmanoid_module(swarmanoid_test_medium)
target_link_libraries(swarmanoid_test_medium PRIVATE swarmanoid_simulator)
set_target_properties(swarmanoid_test_medium PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})
add_dependencies(swarmanoid_test_plugins swarmanoid_test_medium)
