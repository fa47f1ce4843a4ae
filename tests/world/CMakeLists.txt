midas_add_test(world_route_test SOURCES route_test.cpp DEPS midas::world)
