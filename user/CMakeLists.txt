# user/: what users write. Every folder under controllers/ and loop_functions/ that has a
# CMakeLists.txt is part of the build (scripts/create_behavior_controller.sh relies on this).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/behaviors/CMakeLists.txt)
  add_subdirectory(behaviors)
endif()
foreach(kind controllers loop_functions)
  file(GLOB children CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*/CMakeLists.txt)
  list(SORT children)
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    add_subdirectory(${dir})
  endforeach()
endforeach()
