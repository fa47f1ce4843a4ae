# The web server of `midas serve`: JSON API, live view (WebSocket and event stream), and the
# page of web/ embedded at build time. The network is Boost.Beast's (Debian's libboost1.81-dev,
# header-only: HTTP/1.1 and WebSocket on Boost.Asio), in net.cpp alone.
find_package(Boost 1.81 REQUIRED CONFIG COMPONENTS headers)

file(GLOB web_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/*)
set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${web_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DASSET_DIR=${PROJECT_SOURCE_DIR}/web -DOUTPUT=${web_assets_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding web/ into the midas binary")

set(server_sources server.cpp queue_routes.cpp net.cpp request_guard.cpp live_mission.cpp views.cpp mission_backend.cpp
                   state_snapshot.cpp ${web_assets_cpp})
set(server_deps midas::supervisor midas::robot midas::world midas::scenario midas::plan midas::common
                nlohmann_json::nlohmann_json)

midas_add_library(server SOURCES ${server_sources} DEPS ${server_deps} PRIVATE_DEPS Boost::headers)
find_package(Threads REQUIRED)
target_link_libraries(midas_server PUBLIC Threads::Threads)
