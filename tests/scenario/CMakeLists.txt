midas_add_test(scenario_handler_call_test SOURCES handler_call_test.cpp DEPS midas::scenario)
midas_add_test(scenario_xml_test SOURCES isen_xml_test.cpp DEPS midas::scenario)
midas_add_test(scenario_views_test SOURCES views_test.cpp DEPS midas::scenario ${MIDAS_PUGIXML})
midas_add_test(scenario_source_text_test SOURCES source_text_test.cpp DEPS midas::scenario)
