midas_add_library(robot
  SOURCES component.cpp sim_world.cpp sim_base.cpp sim_arm.cpp sim_camera.cpp sim_robot.cpp faults.cpp
          sam_handlers.cpp description.cpp command_handlers.cpp sim_link.cpp
  DEPS midas::exec midas::world midas::common)
