# Inside the main build: the runtime for the build machine, the host robot executables, and the
# ARM build of the same controllers as an external project.

# The runtime, natively: the HIL tests drive it without an emulator, and it shows that the
# runtime builds wherever common/ does.
add_library(swarmanoid_robot_runtime STATIC ${SWARMANOID_ROBOT_RUNTIME_SOURCES})
target_link_libraries(swarmanoid_robot_runtime PUBLIC swarmanoid_common)
target_compile_definitions(swarmanoid_robot_runtime PRIVATE SWARMANOID_ROBOT_TYPE="foot-bot")

# <controller>_robot for the build machine: the controller module's own sources and libraries
# (read from its target), compiled into an executable with the runtime's main.
set(SWARMANOID_HOST_ROBOT_CONTROLLERS footbot_diffusion footbot_diffusion_bt CACHE STRING
    "Controllers to build as robot executables for the build machine")
set(SWARMANOID_ROBOT_EXECUTABLES "")
foreach(controller IN LISTS SWARMANOID_HOST_ROBOT_CONTROLLERS)
  if(NOT TARGET ${controller})
    continue()
  endif()
  get_target_property(sources ${controller} SOURCES)
  get_target_property(source_dir ${controller} SOURCE_DIR)
  get_target_property(libraries ${controller} LINK_LIBRARIES)
  set(absolute_sources "")
  foreach(s IN LISTS sources)
    if(NOT IS_ABSOLUTE ${s})
      set(s ${source_dir}/${s})
    endif()
    list(APPEND absolute_sources ${s})
  endforeach()
  add_executable(${controller}_robot ${absolute_sources} ${SWARMANOID_ROBOT_MAIN})
  target_link_libraries(${controller}_robot PRIVATE swarmanoid_robot_runtime ${libraries})
  # The behavior repository's registrations, as the robot build compiles them in.
  if(TARGET swarmanoid_behaviors)
    target_sources(${controller}_robot PRIVATE ${SWARMANOID_BEHAVIOR_REGISTRATIONS})
    target_link_libraries(${controller}_robot PRIVATE swarmanoid_behaviors)
  endif()
  list(APPEND SWARMANOID_ROBOT_EXECUTABLES ${controller}_robot)
endforeach()
add_custom_target(swarmanoid_host_robots DEPENDS ${SWARMANOID_ROBOT_EXECUTABLES})

add_executable(swarmanoid_libm_probe ${CMAKE_CURRENT_LIST_DIR}/../tools/libm_probe.cpp)
target_link_libraries(swarmanoid_libm_probe PRIVATE swarmanoid_common)

# The ARM build: the same controllers cross-compiled into <build>/arm/bin/ (the HIL test runs
# them under qemu-arm). On by default when Debian's armel cross compiler is installed
# (scripts/packages/cross.txt); each build of the main tree rebuilds it incrementally.
find_program(SWARMANOID_ARM_CXX arm-linux-gnueabi-g++)
if(SWARMANOID_ARM_CXX)
  set(arm_default ON)
else()
  set(arm_default OFF)
endif()
option(SWARMANOID_BUILD_ROBOT "Cross-compile the robot executables for the i.MX31 boards" ${arm_default})
if(SWARMANOID_BUILD_ROBOT)
  include(ExternalProject)
  set(arm_controllers "")
  foreach(controller IN LISTS SWARMANOID_HOST_ROBOT_CONTROLLERS)
    if(TARGET ${controller})
      list(APPEND arm_controllers ${controller})
    endif()
  endforeach()
  string(REPLACE ";" "|" arm_controllers_arg "${arm_controllers}")
  ExternalProject_Add(swarmanoid_robot_arm
    SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/..
    BINARY_DIR ${CMAKE_BINARY_DIR}/arm
    LIST_SEPARATOR |
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_LIST_DIR}/../toolchain/imx31.cmake
      -DCMAKE_BUILD_TYPE=Release
      -DSWARMANOID_ROBOT=footbot
      -DSWARMANOID_ROBOT_CONTROLLERS=${arm_controllers_arg}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD OFF)
endif()

# The integration tests (tests/integration/real_robot/) run these executables: once every
# directory is processed (the test target is defined after this one), make the tests depend on
# them and tell the tests where they are.
function(swarmanoid_robot_test_wiring)
  if(NOT TARGET integration_tests)
    return()
  endif()
  add_dependencies(integration_tests swarmanoid_host_robots swarmanoid_libm_probe)
  target_compile_definitions(integration_tests PRIVATE
    SWARMANOID_HOST_ROBOT_DIR="${CMAKE_BINARY_DIR}/bin"
    SWARMANOID_LIBM_PROBE="$<TARGET_FILE:swarmanoid_libm_probe>")
  if(SWARMANOID_BUILD_ROBOT)
    add_dependencies(integration_tests swarmanoid_robot_arm)
    target_compile_definitions(integration_tests PRIVATE SWARMANOID_ARM_ROBOT_DIR="${CMAKE_BINARY_DIR}/arm/bin")
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL swarmanoid_robot_test_wiring)
