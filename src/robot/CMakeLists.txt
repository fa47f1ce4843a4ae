midas_add_library(robot
  SOURCES component.cpp sim_world.cpp sim_base.cpp sim_arm.cpp sim_camera.cpp sim_robot.cpp faults.cpp
          sam_handlers.cpp
  DEPS midas::exec midas::common)
# The world stage (data types, route planner) is built on its own branch; until it is merged only
# its headers are used here.
if(TARGET midas::world)
  target_link_libraries(midas_robot PUBLIC midas::world)
endif()
