midas_add_library(package
  SOURCES requests.cpp understand.cpp person_text.cpp robot_package.cpp typed_problem.cpp words.cpp
  DEPS midas::robot midas::translate midas::world midas::pddl midas::exec midas::common)
