add_executable(bench_translate bench_translate.cpp)
target_compile_options(bench_translate PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(bench_translate PRIVATE midas::translate midas::scenario midas::plan)
target_compile_definitions(bench_translate PRIVATE MIDAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
