add_executable(bench_mqtt bench_mqtt.cpp)
target_compile_options(bench_mqtt PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(bench_mqtt PRIVATE midas::mqtt)
