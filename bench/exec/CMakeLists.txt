add_executable(bench_exec bench_exec.cpp)
target_compile_options(bench_exec PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(bench_exec PRIVATE midas::exec midas::scenario)
