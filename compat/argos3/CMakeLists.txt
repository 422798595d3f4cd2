# The ARGoS3 compatibility layer: ARGoS3's headers (include/argos3/...), the library ARGoS3
# projects link (libargos3core_simulator.so, and the plugin library names they name, as links
# to it), the core plugin that loads it, and the ARGoS CMake package that find_package(ARGoS)
# finds in an ARGoS3 project's own CMakeLists.txt.
#
#   build tree:  lib/argos3/libargos3core_simulator.so (+ libargos3plugin_simulator_*.so)
#                lib/cmake/ARGoS/ARGoSConfig.cmake
#                bin/argos3 (ARGoS3's command line: swarmanoid argos3 "$@")
#   install:     the same under the prefix, headers in include/argos3/

set(ARGOS3_LIBRARY_DIR ${CMAKE_BINARY_DIR}/lib/argos3)
# The library names ARGoS3 projects link (ARGoS3's plugin libraries): all are this layer.
set(ARGOS3_PLUGIN_NAMES footbot genericrobot entities dynamics2d dynamics3d pointmass3d media eyebot epuck)

add_library(argos3core_simulator SHARED
  configuration.cpp
  control_interface.cpp
  controller_adapter.cpp
  datatypes.cpp
  device_bridges.cpp
  entities.cpp
  log.cpp
  loop_functions.cpp
  registration.cpp
  rng.cpp
  robot_link.cpp
  session.cpp
  simulator.cpp)
target_include_directories(argos3core_simulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(argos3core_simulator PUBLIC swarmanoid_simulator)
set_target_properties(argos3core_simulator PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${ARGOS3_LIBRARY_DIR}
  INSTALL_RPATH "$ORIGIN/..")
install(TARGETS argos3core_simulator LIBRARY DESTINATION lib/argos3)

# ARGoS3's plugin libraries, as links to the layer (so that -largos3plugin_simulator_footbot
# resolves too, for projects that link by name).
foreach(name ${ARGOS3_PLUGIN_NAMES})
  add_custom_command(TARGET argos3core_simulator POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink libargos3core_simulator.so
            ${ARGOS3_LIBRARY_DIR}/libargos3plugin_simulator_${name}.so
    VERBATIM)
  install(CODE "file(CREATE_LINK libargos3core_simulator.so
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/argos3/libargos3plugin_simulator_${name}.so\" SYMBOLIC)")
endforeach()

# The core plugin: <argos3_robot>, and the layer loaded at start.
swarmanoid_add_plugin(argos3 plugin/argos3_plugin.cpp)
target_link_libraries(swarmanoid_argos3 PRIVATE argos3core_simulator)

# ARGoS3's command line.
configure_file(argos3.sh ${CMAKE_BINARY_DIR}/bin/argos3 COPYONLY FILE_PERMISSIONS
               OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(PROGRAMS argos3.sh DESTINATION bin RENAME argos3)

# The CMake package, for the build tree and for the install tree.
if(TARGET swarmanoid_lua_controller)
  set(ARGOS3_WITH_LUA TRUE)
else()
  set(ARGOS3_WITH_LUA FALSE)
endif()
set(ARGOS3_PACKAGE_VERSION ${PROJECT_VERSION})
set(ARGOS3_CONFIG_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")
set(ARGOS3_CONFIG_LIBRARY_DIR "${ARGOS3_LIBRARY_DIR}")
set(ARGOS3_CONFIG_PREFIX "${CMAKE_BINARY_DIR}")
configure_file(ARGoSConfig.cmake.in ${CMAKE_BINARY_DIR}/lib/cmake/ARGoS/ARGoSConfig.cmake @ONLY)
set(ARGOS3_CONFIG_INCLUDE_DIR "\${_argos_prefix}/include")
set(ARGOS3_CONFIG_LIBRARY_DIR "\${_argos_prefix}/lib/argos3")
set(ARGOS3_CONFIG_PREFIX "\${_argos_prefix}")
configure_file(ARGoSConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/install/ARGoSConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/ARGoSConfig.cmake DESTINATION lib/cmake/ARGoS)
install(DIRECTORY include/argos3 DESTINATION include)
