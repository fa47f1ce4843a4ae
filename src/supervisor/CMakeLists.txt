midas_add_library(supervisor
  SOURCES mission.cpp mission_run.cpp told_in_words.cpp belief.cpp request_queue.cpp
  DEPS midas::package midas::robot midas::world midas::translate midas::planner midas::pddl midas::exec midas::common)
