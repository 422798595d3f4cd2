# A small ARGoS3 project, written as ARGoS3 projects are (find_package(ARGoS), libraries built
# into build/ and named from the experiment files), that the tests build and run against
# swarmanoid's ARGoS3 layer. The suite builds it into <build>/tests/argos3/build; by hand:
#   scripts/build_argos_project tests/argos3 && cd tests/argos3 && argos3 -c experiments/walk.argos
cmake_minimum_required(VERSION 3.8.0)
project(argos3_test_project CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ARGoS REQUIRED)
include_directories(${CMAKE_CURRENT_SOURCE_DIR} ${ARGOS_INCLUDE_DIRS})
link_directories(${ARGOS_LIBRARY_DIR})
link_libraries(${ARGOS_LDFLAGS})

add_subdirectory(controllers)
add_subdirectory(loop_functions)
add_subdirectory(embedding)
