midas_add_library(pddl SOURCES sexpr.cpp parser.cpp ast.cpp DEPS midas::common)
