# The SCXML view run in Qt 6's SCXML engine and compared with midas's own run (issue 18). Built
# when CMake finds Qt 6 SCXML, which scripts/setup installs (qt6-scxml-dev).
find_package(Qt6 6.2 QUIET COMPONENTS Scxml)
if(NOT Qt6Scxml_FOUND)
  message(STATUS "Qt 6 SCXML not found: tests/scxml is not built (scripts/setup installs qt6-scxml-dev)")
  return()
endif()

add_executable(scxml_engine_check main.cpp recorded_run.cpp platform.hpp platform.cpp engine_run.cpp)
set_target_properties(scxml_engine_check PROPERTIES AUTOMOC ON)
target_compile_options(scxml_engine_check PRIVATE ${MIDAS_WARNINGS})
target_link_libraries(scxml_engine_check PRIVATE midas::scenario midas::common Qt6::Scxml nlohmann_json::nlohmann_json
                      ${MIDAS_PUGIXML})
add_dependencies(scxml_engine_check midas)

# scxml_case(NAME RUN midas-arguments... [SCENARIO file]): a fixture runs `midas RUN...` with
# --trace (and, for `midas run`, --save, whose scenario.xml is then the one checked); the check
# exports the scenario, runs it in Qt's engine with the trace's events and compares.
set(scxml_runs ${CMAKE_CURRENT_BINARY_DIR}/runs)
function(scxml_case name)
  cmake_parse_arguments(ARG "" "SCENARIO" "RUN" ${ARGN})
  set(dir ${scxml_runs}/${name})
  set(scenario ${ARG_SCENARIO})
  set(save)
  if(NOT scenario)
    set(scenario ${dir}/scenario.xml)
    set(save --save ${dir})
  endif()
  # A run that does not reach its goal still leaves its trace; the check needs only that.
  add_test(NAME scxml_run_${name}
           COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && shift && \"$@\"; test -s \"$0\"" ${dir}/trace.jsonl ${dir}
                   $<TARGET_FILE:midas> ${ARG_RUN} ${save} --trace ${dir}/trace.jsonl
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scxml_run_${name} PROPERTIES FIXTURES_SETUP scxml_${name})
  add_test(NAME scxml_engine_${name} COMMAND scxml_engine_check ${scenario} ${dir}/trace.jsonl
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scxml_engine_${name} PROPERTIES FIXTURES_REQUIRED scxml_${name}
                       ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endfunction()

# The packages' generated scenarios, with the simulated robot's events. Qt's engine parses each
# expression anew at every evaluation, so these runs tick every 100 ms rather than every 10.
scxml_case(sam_bring RUN run examples/sam -q --tick-ms 100 --goal "bring migralgine to the person")
scxml_case(sam_hand RUN run examples/sam -q --tick-ms 100 --goal "hand the glass to the person")
scxml_case(sam_put RUN run examples/sam -q --tick-ms 100 --goal "put the glass on the shelf")
scxml_case(sam_bumper RUN run examples/sam -q --tick-ms 100 --goal "bring migralgine to the person" --fault bumper@20)
scxml_case(sam_emergency RUN run examples/sam -q --tick-ms 100 --goal "bring migralgine to the person" --fault emergency-stop@30)
scxml_case(caddy_tea RUN run examples/caddy -q --tick-ms 100 --goal "help me make tea")
scxml_case(caddy_take RUN run examples/caddy -q --tick-ms 100 --goal "take cup to dining-table")
scxml_case(caddy_door RUN run examples/caddy -q --tick-ms 100 --goal "open kitchen-door")
# The tests' scenario files, with built-in handlers and stubs (midas exec --stub-unknown).
scxml_case(table3 SCENARIO examples/sam/table3.xml
           RUN exec examples/sam/table3.xml --stub-unknown --event event2@10 --event event3@20 --event event4@30
               --event event8@40 --event event9@50)
scxml_case(table2 SCENARIO tests/data/sam-table2-scenario.xml
           RUN exec tests/data/sam-table2-scenario.xml --stub-unknown --event Manus_ArmCommandFulfilled@100
               --event Base_MoveFulfilled@200 --event Manus_ArmCommandFulfilled@300 --event Camera_ObjectRecognized@400
               --event Base_ApproachFailed@500)
scxml_case(pick SCENARIO tests/data/exec/pick.xml RUN exec tests/data/exec/pick.xml --event Go@100)
scxml_case(pick_emergency SCENARIO tests/data/exec/pick.xml RUN exec tests/data/exec/pick.xml --event Emergency@50)
set(first tests/data/scxml/all-states-first.xml)
scxml_case(all_states_stop SCENARIO ${first}
           RUN exec ${first} --event Go@100 --event Go@200 --event Go@200 --event Jump@400 --event Stop@600)
scxml_case(all_states_finish SCENARIO ${first}
           RUN exec ${first} --event Go@100 --event Go@100 --event Finish@300 --event Finish@400)
scxml_case(all_states_watchdog SCENARIO ${first} RUN exec ${first} --event Go@100)
set(agents tests/data/scxml/two-agents.xml)
scxml_case(agents_done SCENARIO ${agents} RUN exec ${agents} --event Pause@50)
scxml_case(agents_emergency SCENARIO ${agents} RUN exec ${agents} --event Pause@50 --event Emergency@120)
