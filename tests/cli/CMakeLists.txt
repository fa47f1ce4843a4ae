# Issue 2: `midas` must load no HTTP, MQTT or TLS library (they are midas-net's, docs/cli.md).
add_test(NAME cli.midas_needs_no_network_library
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:midas> -DEXPECT=absent
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/no_network_library.cmake)
# The control: the same check finds them in midas-net, which serves the page and talks MQTT.
add_test(NAME cli.the_network_check_finds_midas_nets_libraries
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:midas-net> -DEXPECT=present
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/no_network_library.cmake)

midas_add_test(cli_run_test SOURCES run_test.cpp DEPS midas::common)
midas_add_test(cli_golden_test SOURCES golden_test.cpp DEPS midas::common)
midas_add_test(cli_registry_options_test SOURCES registry_options_test.cpp
               DEPS midas::common midas::planner midas::scenario)
