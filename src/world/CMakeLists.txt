find_package(PNG REQUIRED)
midas_add_library(world
  SOURCES world_model.cpp occupancy_map.cpp route.cpp world_file.cpp extract.cpp render.cpp
  DEPS midas::common
  PRIVATE_DEPS ${MIDAS_YAML_CPP} ${MIDAS_PNG})
target_include_directories(midas_world PRIVATE ${PNG_INCLUDE_DIRS})
