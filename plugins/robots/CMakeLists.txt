# Each robot's plugin home (its entity type, simulated devices and drawing), for every robot of
# the list (cmake/robots.cmake), and the devices they share.
include(${PROJECT_SOURCE_DIR}/cmake/robots.cmake)
foreach(robot generic ${SWARMANOID_ROBOTS})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${robot}/CMakeLists.txt)
    message(FATAL_ERROR "cmake/robots.cmake lists the robot '${robot}', but plugins/robots/${robot}/CMakeLists.txt "
                        "does not exist (docs/adding-a-robot.md)")
  endif()
  add_subdirectory(${robot})
endforeach()
