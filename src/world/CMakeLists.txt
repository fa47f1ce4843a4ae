midas_add_library(world
  SOURCES world_model.cpp occupancy_map.cpp route.cpp
  DEPS midas::common
  PRIVATE_DEPS yaml-cpp)
