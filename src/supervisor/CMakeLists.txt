midas_add_library(supervisor
  SOURCES mission.cpp mission_run.cpp belief.cpp
  DEPS midas::package midas::robot midas::world midas::translate midas::planner midas::pddl midas::exec midas::common)
