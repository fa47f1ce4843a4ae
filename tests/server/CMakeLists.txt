# The server's API over real HTTP on an ephemeral loopback port, with a mission double; and
# serve_double, the double behind a server on its own, for the browser tests (tests/web).
# The tests' HTTP client is cpp-httplib's; the WebSocket client Boost.Beast's, as the server.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED cpp-httplib)
find_package(Boost 1.81 REQUIRED CONFIG COMPONENTS headers)

add_library(server_mission_double STATIC mission_double.cpp)
target_compile_options(server_mission_double PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(server_mission_double PUBLIC midas::server midas::translate midas::plan midas::common)
target_compile_definitions(server_mission_double PUBLIC MIDAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(server_mission_double PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(serve_double serve_double.cpp)
target_compile_options(serve_double PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(serve_double PRIVATE server_mission_double)

midas_add_test(server_tests
  SOURCES api_test.cpp views_test.cpp request_guard_test.cpp hostile_test.cpp live_view_test.cpp queue_test.cpp
  DEPS server_mission_double nlohmann_json::nlohmann_json ${HTTPLIB_LINK_LIBRARIES} Boost::headers)
target_compile_options(server_tests PRIVATE ${HTTPLIB_CFLAGS_OTHER})
add_dependencies(server_tests serve_double)
