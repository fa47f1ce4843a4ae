# Stages in dependency order: each may use only those listed before it.
set(MIDAS_STAGES common plan pddl planner scenario translate exec world robot supervisor server)
set(MIDAS_STAGES ${MIDAS_STAGES} PARENT_SCOPE)  # fuzz/ and bench/ link the stages by this list too
foreach(stage IN LISTS MIDAS_STAGES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
add_subdirectory(cli)
