find_package(PNG REQUIRED)
midas_add_library(world
  SOURCES world_model.cpp occupancy_map.cpp route.cpp world_file.cpp extract.cpp render.cpp
  DEPS midas::common
  PRIVATE_DEPS yaml-cpp PNG::PNG)
