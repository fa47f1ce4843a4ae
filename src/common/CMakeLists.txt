midas_add_library(common SOURCES diagnostic.cpp files.cpp yaml_depth.cpp)
