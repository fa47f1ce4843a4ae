midas_add_library(translate
  SOURCES handler_library.cpp translator.cpp
  DEPS midas::scenario midas::plan midas::common)
