# A helper that writes a trace until it is killed, for the crash-survival test.
add_executable(exec_trace_victim trace_victim.cpp)
target_compile_options(exec_trace_victim PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(exec_trace_victim PRIVATE midas::exec)

midas_add_test(exec_tests
  SOURCES registry_test.cpp load_test.cpp order_test.cpp events_test.cpp agents_test.cpp
          variables_test.cpp trace_test.cpp trace_golden_test.cpp cli_test.cpp entry_check_test.cpp
          observers_test.cpp
  DEPS midas::exec nlohmann_json::nlohmann_json)
target_include_directories(exec_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(exec_tests PRIVATE EXEC_TRACE_VICTIM="$<TARGET_FILE:exec_trace_victim>")
add_dependencies(exec_tests exec_trace_victim)
