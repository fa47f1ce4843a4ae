add_executable(bench_world bench_world.cpp)
target_compile_options(bench_world PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(bench_world PRIVATE midas::world)
target_compile_definitions(bench_world PRIVATE MIDAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_home_graph bench_home_graph.cpp)
target_compile_options(bench_home_graph PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(bench_home_graph PRIVATE midas::world midas::pddl)
target_compile_definitions(bench_home_graph PRIVATE MIDAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
