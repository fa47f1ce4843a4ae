midas_add_library(exec
  SOURCES values.cpp registry.cpp builtins.cpp compile.cpp executor.cpp trace_writer.cpp trace_reader.cpp
          stubs.cpp progress_lines.cpp
  DEPS midas::scenario midas::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(midas_exec PUBLIC Threads::Threads)
