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

# The browser viewer (simulator/webview/, docs/viewer.md): a library of its own, so that only it
# includes Boost.Beast, linked by the command. Built when Boost's headers and zstd are there.
find_package(Boost 1.70 QUIET)
find_path(ZSTD_INCLUDE_DIR zstd.h)
find_library(ZSTD_LIBRARY zstd)
if(Boost_FOUND AND ZSTD_INCLUDE_DIR AND ZSTD_LIBRARY)
  add_library(swarmanoid_webview_server SHARED
    webview/frames.cpp
    webview/inspect.cpp
    webview/recording.cpp
    webview/viewer.cpp
    webview/web_server.cpp)
  target_include_directories(swarmanoid_webview_server PRIVATE ${Boost_INCLUDE_DIRS} ${ZSTD_INCLUDE_DIR})
  target_link_libraries(swarmanoid_webview_server PUBLIC swarmanoid_simulator PRIVATE ${ZSTD_LIBRARY} Threads::Threads)
  # The page: its own files and three.js from npm (scripts/setup), copied into the build, where
  # the server reads them at start (or SWARMANOID_WEBVIEW_DIR).
  set(SWARMANOID_WEBVIEW_DIR ${CMAKE_BINARY_DIR}/share/swarmanoid/webview)
  set(_npm ${PROJECT_SOURCE_DIR}/third_party/webview/node_modules/three)
  set(_page_sources ${CMAKE_CURRENT_SOURCE_DIR}/webview/page/index.html ${CMAKE_CURRENT_SOURCE_DIR}/webview/page/viewer.js)
  set(_page_outputs ${SWARMANOID_WEBVIEW_DIR}/index.html ${SWARMANOID_WEBVIEW_DIR}/viewer.js)
  if(EXISTS ${_npm}/build/three.module.js)
    list(APPEND _page_sources ${_npm}/build/three.module.js ${_npm}/examples/jsm/controls/OrbitControls.js)
    list(APPEND _page_outputs ${SWARMANOID_WEBVIEW_DIR}/three.module.js ${SWARMANOID_WEBVIEW_DIR}/OrbitControls.js)
  else()
    message(STATUS "webview: three.js is not installed (scripts/setup runs npm ci in third_party/webview): "
                   "swarmanoid run --serve will say so")
  endif()
  add_custom_command(OUTPUT ${_page_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SWARMANOID_WEBVIEW_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${_page_sources} ${SWARMANOID_WEBVIEW_DIR}
    DEPENDS ${_page_sources})
  add_custom_target(swarmanoid_webview_page ALL DEPENDS ${_page_outputs})
  add_dependencies(swarmanoid_webview_server swarmanoid_webview_page)
  target_compile_definitions(swarmanoid_webview_server PRIVATE
    SWARMANOID_WEBVIEW_BUILD_DIR="${SWARMANOID_WEBVIEW_DIR}"
    SWARMANOID_WEBVIEW_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/share/swarmanoid/webview")
  install(TARGETS swarmanoid_webview_server LIBRARY DESTINATION lib)
  install(FILES ${_page_outputs} DESTINATION share/swarmanoid/webview)
  target_link_libraries(swarmanoid PRIVATE swarmanoid_webview_server)
  target_compile_definitions(swarmanoid PRIVATE SWARMANOID_WEBVIEW=1)
else()
  message(STATUS "webview: not built (needs Boost's headers and zstd: scripts/setup installs libboost-dev "
                 "and libzstd-dev); swarmanoid run --serve and --record say so")
endif()
