midas_add_library(robot
  SOURCES component.cpp robot_state.cpp sim_world.cpp sim_base.cpp sim_arm.cpp sim_camera.cpp sim_robot.cpp sim_home.cpp sim_spec.cpp
          faults.cpp description.cpp command_handlers.cpp sim_link.cpp
  DEPS midas::exec midas::world midas::common)
