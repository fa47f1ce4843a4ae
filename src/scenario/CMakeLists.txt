midas_add_library(scenario SOURCES scenario.cpp DEPS midas::common)
