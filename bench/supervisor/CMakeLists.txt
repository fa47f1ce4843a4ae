add_executable(bench_supervisor bench_supervisor.cpp)
target_compile_options(bench_supervisor PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(bench_supervisor PRIVATE midas::supervisor)
target_compile_definitions(bench_supervisor PRIVATE MIDAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
