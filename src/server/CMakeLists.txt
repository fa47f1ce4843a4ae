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

set(server_sources server.cpp live_mission.cpp views.cpp ${web_assets_cpp})
set(server_deps midas::scenario midas::plan midas::common nlohmann_json::nlohmann_json)
# The real mission and the simulated world, when their stages are built.
if(TARGET midas_supervisor)
  list(APPEND server_sources mission_backend.cpp)
  list(APPEND server_deps midas::supervisor)
endif()
if(TARGET midas_robot)
  list(APPEND server_sources sim_snapshot.cpp)
  list(APPEND server_deps midas::robot)
else()
  list(APPEND server_sources no_sim_world.cpp)
endif()

midas_add_library(server SOURCES ${server_sources} DEPS ${server_deps} PRIVATE_DEPS ${HTTPLIB_LINK_LIBRARIES})
target_compile_options(midas_server PRIVATE ${HTTPLIB_CFLAGS_OTHER})
target_include_directories(midas_server PRIVATE ${HTTPLIB_INCLUDE_DIRS})
if(TARGET midas_supervisor)
  target_compile_definitions(midas_server PUBLIC MIDAS_HAVE_MISSION=1)
endif()
find_package(Threads REQUIRED)
target_link_libraries(midas_server PUBLIC Threads::Threads)
