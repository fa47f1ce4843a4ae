# The `midas` command: a thin shell over the stage libraries. Each subcommand lives in its own
# cmd_<name>.cpp and registers itself (see command.hpp), so adding one touches no other file.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(midas ${cli_sources})
target_compile_options(midas PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(midas PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(stage IN LISTS MIDAS_STAGES)
  if(TARGET midas_${stage})
    target_link_libraries(midas PRIVATE midas::${stage})
  endif()
endforeach()
target_compile_definitions(midas PRIVATE MIDAS_VERSION="${PROJECT_VERSION}")
install(TARGETS midas RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
