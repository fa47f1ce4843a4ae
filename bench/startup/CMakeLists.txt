add_executable(bench_startup bench_startup.cpp)
target_compile_options(bench_startup PRIVATE ${MIDAS_WARNINGS})
target_compile_definitions(bench_startup PRIVATE MIDAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 MIDAS_BINARY="$<TARGET_FILE:midas>")
add_dependencies(bench_startup midas)
