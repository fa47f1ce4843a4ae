midas_add_test(world_route_test SOURCES route_test.cpp DEPS midas::world)
midas_add_test(world_render_test SOURCES render_test.cpp DEPS midas::world)
midas_add_test(world_test SOURCES map_test.cpp world_file_test.cpp DEPS midas::world)
midas_add_test(world_connectivity_test SOURCES connectivity_test.cpp DEPS midas::world)
midas_add_test(world_cli_test SOURCES cli_test.cpp DEPS midas::common)
# The home graph and the binding, read with midas's PDDL parser.
midas_add_test(world_binding_test SOURCES binding_test.cpp DEPS midas::world midas::pddl)
midas_add_test(world_home_graph_test SOURCES home_graph_test.cpp DEPS midas::world midas::pddl)
midas_add_test(world_route_cache_test SOURCES route_cache_test.cpp DEPS midas::world)
