midas_add_test(world_route_test SOURCES route_test.cpp DEPS midas::world)
midas_add_test(world_test SOURCES map_test.cpp world_file_test.cpp DEPS midas::world)
