# simulator/python/: the Python module, a front end beside the command line (docs/python.md).
# Built into build/python/swarmanoid/ (the native part _swarmanoid and the package's .py files),
# installed into lib/python3/dist-packages/swarmanoid/. Debian's pybind11 and numpy
# (scripts/packages/python.txt), for Debian's Python: /usr/bin/python3 unless
# -DPython_EXECUTABLE says otherwise (python3 on PATH may be another interpreter without them).
# Not in sanitizer builds: their runtime cannot be loaded into an uninstrumented interpreter.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  unset(SWARMANOID_PYTHON_EXECUTABLE CACHE)
  message(STATUS "swarmanoid: no Python module (pybind11-dev and python3-dev are needed: scripts/setup)")
  return()
endif()
set(SWARMANOID_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set(SWARMANOID_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the Python the module is built for")
set(SWARMANOID_PYTHON_MODULE_DIR ${SWARMANOID_PYTHON_DIR} CACHE INTERNAL "where the package is built")

# NO_EXTRAS: no link-time optimisation (it made the module's link take a minute of the gate;
# the module's hot loops are in the simulator's libraries), hidden symbols set here instead.
pybind11_add_module(_swarmanoid MODULE NO_EXTRAS module.cpp devices.cpp recording.cpp)
target_link_libraries(_swarmanoid PRIVATE swarmanoid_simulator)
target_include_directories(_swarmanoid PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(_swarmanoid PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${SWARMANOID_PYTHON_DIR}/swarmanoid
  INSTALL_RPATH "$ORIGIN/../../..")

# The package's Python files, copied beside the native part.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmanoid/*.py)
set(package_outputs)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${SWARMANOID_PYTHON_DIR}/swarmanoid/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${SWARMANOID_PYTHON_DIR}/swarmanoid/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND package_outputs ${SWARMANOID_PYTHON_DIR}/swarmanoid/${name})
endforeach()
add_custom_target(swarmanoid_python_package ALL DEPENDS ${package_outputs})
add_dependencies(_swarmanoid swarmanoid_python_package)

install(TARGETS _swarmanoid LIBRARY DESTINATION lib/python3/dist-packages/swarmanoid)
install(FILES ${package_sources} DESTINATION lib/python3/dist-packages/swarmanoid)
