# Helpers for plugin libraries.
#
# swarmanoid_add_plugin(NAME src...)      a core plugin: libswarmanoid_NAME.so, loaded at start
# swarmanoid_add_controller(NAME src...)  a user controller library: libNAME.so, loaded by the
#                                         XML's library="..." attribute; links only common/
# swarmanoid_add_plugin_module(TARGET src...)  a plugin library that links only common/
#                                         (behaviors, utilities): libTARGET.so unless its
#                                         OUTPUT_NAME says otherwise
#
# Each library is a real MODULE (dlopen-able, never linked against), compiled with hidden
# visibility so that its registration list and helpers stay private; its entry points
# (plugin_entry.cpp; its registration list is plugin_list.cpp) are the only exported symbols of
# its own.

set(SWARMANOID_PLUGIN_ENTRY ${CMAKE_CURRENT_LIST_DIR}/../common/plugin/plugin_entry.cpp
                            ${CMAKE_CURRENT_LIST_DIR}/../common/plugin/plugin_list.cpp)

function(_swarmanoid_module target)
  target_sources(${target} PRIVATE ${SWARMANOID_PLUGIN_ENTRY})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${SWARMANOID_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    PREFIX "lib")
  set_property(GLOBAL APPEND PROPERTY SWARMANOID_MODULES ${target})
endfunction()

function(swarmanoid_add_plugin name)
  add_library(swarmanoid_${name} MODULE ${ARGN})
  _swarmanoid_module(swarmanoid_${name})
  target_link_libraries(swarmanoid_${name} PRIVATE swarmanoid_simulator)
  install(TARGETS swarmanoid_${name} LIBRARY DESTINATION lib/swarmanoid)
endfunction()

function(swarmanoid_add_controller name)
  add_library(${name} MODULE ${ARGN})
  _swarmanoid_module(${name})
  target_link_libraries(${name} PRIVATE swarmanoid_common)
  install(TARGETS ${name} LIBRARY DESTINATION lib/swarmanoid)
endfunction()

function(swarmanoid_add_plugin_module target)
  add_library(${target} MODULE ${ARGN})
  _swarmanoid_module(${target})
  target_link_libraries(${target} PRIVATE swarmanoid_common)
  install(TARGETS ${target} LIBRARY DESTINATION lib/swarmanoid)
endfunction()
