# MIDAS_STAGES, the stages in dependency order, is set in the top-level CMakeLists.txt.
foreach(stage IN LISTS MIDAS_STAGES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
add_subdirectory(cli)
