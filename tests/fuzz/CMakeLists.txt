# Fuzz targets (issue 11). Each target is one source with LLVMFuzzerTestOneInput, built two ways:
#   <target>_replay  always: runs the target over its seeds and every past crash
#                    (regressions/<target>/) as an ordinary test, in every build (ASan too);
#   <target>         with -DSWARMANOID_FUZZ=ON (clang): the libFuzzer executable that
#                    scripts/fuzz runs.
set(fuzz_targets fuzz_experiment_loader fuzz_config_getters fuzz_hil_decoder)
if(TARGET swarmanoid_lua_controller)
  list(APPEND fuzz_targets fuzz_lua_host)
endif()
set(fuzz_plugin_path "${SWARMANOID_PLUGIN_DIR}:${SWARMANOID_TEST_PLUGIN_DIR}")

foreach(target IN LISTS fuzz_targets)
  set(kinds ${target}_replay)
  if(SWARMANOID_FUZZ)
    list(APPEND kinds ${target})
  endif()
  foreach(exe IN LISTS kinds)
    add_executable(${exe} ${target}.cpp)
    target_link_libraries(${exe} PRIVATE swarmanoid_simulator)
    target_compile_definitions(${exe} PRIVATE SWARMANOID_FUZZ_PLUGIN_PATH="${fuzz_plugin_path}")
    add_dependencies(${exe} swarmanoid_all_plugins swarmanoid_test_plugins)
  endforeach()
  target_sources(${target}_replay PRIVATE replay_main.cpp)
  if(SWARMANOID_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE SWARMANOID_LIBFUZZER=1)
  endif()

  # The seeds the corpus starts from, and the inputs that once crashed. The Lua host's seeds are
  # symbolic links to the scripts of user/controllers/ and tests/integration/lua/scripts/, so
  # that the corpus follows the scripts as they change.
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  if(target STREQUAL fuzz_experiment_loader)
    list(APPEND inputs ${PROJECT_SOURCE_DIR}/experiments ${PROJECT_SOURCE_DIR}/tests/bad_inputs)
  endif()
  add_test(NAME "fuzz: ${target} replays its seeds and every past crash" COMMAND ${target}_replay ${inputs})
  set_tests_properties("fuzz: ${target} replays its seeds and every past crash" PROPERTIES
    ENVIRONMENT "SWARMANOID_PLUGIN_PATH=${fuzz_plugin_path}" TIMEOUT 300)
endforeach()
if(SWARMANOID_FUZZ)
  add_custom_target(swarmanoid_fuzzers DEPENDS ${fuzz_targets})
endif()
