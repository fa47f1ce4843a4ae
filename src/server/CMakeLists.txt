# The web server of `midas serve`: JSON API, live events, and the page of web/ embedded at build
# time. cpp-httplib comes from Debian (libcpp-httplib-dev), found with pkg-config; its flags
# must match the library's build (it is built with OpenSSL, zlib and brotli support).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED cpp-httplib)

file(GLOB web_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/*)
set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${web_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DASSET_DIR=${PROJECT_SOURCE_DIR}/web -DOUTPUT=${web_assets_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding web/ into the midas binary")

set(server_sources server.cpp request_guard.cpp live_mission.cpp views.cpp mission_backend.cpp sim_snapshot.cpp ${web_assets_cpp})
set(server_deps midas::supervisor midas::robot midas::world midas::scenario midas::plan midas::common
                nlohmann_json::nlohmann_json)

midas_add_library(server SOURCES ${server_sources} DEPS ${server_deps} PRIVATE_DEPS ${HTTPLIB_LINK_LIBRARIES})
target_compile_options(midas_server PRIVATE ${HTTPLIB_CFLAGS_OTHER})
target_include_directories(midas_server PRIVATE ${HTTPLIB_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(midas_server PUBLIC Threads::Threads)
