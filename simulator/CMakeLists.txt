# simulator/: the core (space, entities, plugin interfaces, loader, tick loop) and the command.
add_library(swarmanoid_simulator SHARED
  builtin_entities.cpp
  compat_xml.cpp
  drawing.cpp
  entity.cpp
  experiment_loader.cpp
  geometry.cpp
  media/led_medium.cpp
  media/medium.cpp
  media/range_and_bearing_medium.cpp
  memory_budget.cpp
  hil/hil_bridge.cpp
  output_folder.cpp
  plugin_loader.cpp
  simulation.cpp
  space.cpp
  thread_pool.cpp
  # The core registers its own entity types and media with the plugin macros, into a list of its
  # own (Simulation's constructor hands it to the registry).
  ${PROJECT_SOURCE_DIR}/common/plugin/plugin_list.cpp)
target_link_libraries(swarmanoid_simulator PUBLIC swarmanoid_common Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(swarmanoid_simulator PRIVATE
  SWARMANOID_BUILD_PLUGIN_DIR="${SWARMANOID_PLUGIN_DIR}"
  SWARMANOID_INSTALL_PLUGIN_DIR="${SWARMANOID_INSTALL_PLUGIN_DIR}")
install(TARGETS swarmanoid_simulator LIBRARY DESTINATION lib)

add_executable(swarmanoid cli/main.cpp cli/batch.cpp cli/new_controller.cpp)
target_link_libraries(swarmanoid PRIVATE swarmanoid_simulator)
target_compile_definitions(swarmanoid PRIVATE SWARMANOID_VERSION="${PROJECT_VERSION}")
install(TARGETS swarmanoid RUNTIME DESTINATION bin)

if(NOT SWARMANOID_SANITIZE AND NOT SWARMANOID_TSAN AND NOT SWARMANOID_FUZZ)
  add_subdirectory(python)
endif()
