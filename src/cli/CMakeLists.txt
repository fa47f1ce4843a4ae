# The `midas` command: a thin shell over the stage libraries. Each subcommand lives in its own
# cmd_<name>.cpp and registers itself (see command.hpp), so adding one touches no other file.
#
# Two programs (issue 2, docs/cli.md "Where the commands live"): `midas`, with every command but
# the network ones, and midas-net with those (serve, component, run --broker), which `midas`
# execs. So the commands that need no network load no HTTP, MQTT or TLS library: only midas-net
# links the server and libmosquitto. midas-net sits next to midas in the build tree and in
# libexec/midas once installed.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(network_only cmd_serve.cpp cmd_component.cpp network_in_process.cpp)
set(network_sources main.cpp cmd_run.cpp broker_flags.cpp ${network_only})
list(TRANSFORM network_only PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(TRANSFORM network_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(local_sources ${cli_sources})
list(REMOVE_ITEM local_sources ${network_only})

set(MIDAS_NETWORK_DIR ${CMAKE_INSTALL_LIBEXECDIR}/midas)
file(RELATIVE_PATH libexec_relative ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBEXECDIR}/midas)

# midas_add_cli(<target> STAGES ... SOURCES ...)
function(midas_add_cli target)
  cmake_parse_arguments(ARG "" "" "STAGES;SOURCES" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  target_compile_options(${target} PRIVATE ${MIDAS_WARNINGS})
  target_link_libraries(${target} PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
  foreach(stage IN LISTS ARG_STAGES)
    target_link_libraries(${target} PRIVATE midas::${stage})
  endforeach()
  target_compile_definitions(${target} PRIVATE MIDAS_VERSION="${PROJECT_VERSION}")
endfunction()

set(local_stages ${MIDAS_STAGES})
list(REMOVE_ITEM local_stages server)
midas_add_cli(midas STAGES ${local_stages} SOURCES ${local_sources})
target_compile_definitions(midas PRIVATE MIDAS_LIBEXEC_RELATIVE="${libexec_relative}")
set_target_properties(midas PROPERTIES MIDAS_WITHOUT_MQTT ON)  # see src/mqtt/CMakeLists.txt
if(MIDAS_STATIC_CLI)
  # No shared library at all: no dynamic loader, no symbol lookups at start (docs/cli.md, "Start-up").
  set_target_properties(midas PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_options(midas PRIVATE -static-pie)
endif()
midas_add_cli(midas-net STAGES ${MIDAS_STAGES} SOURCES ${network_sources})
add_dependencies(midas midas-net)  # `ninja src/cli/midas` gives a midas whose serve works

install(TARGETS midas RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS midas-net RUNTIME DESTINATION ${MIDAS_NETWORK_DIR})
