midas_add_test(common_files_test SOURCES files_test.cpp DEPS midas::common)
midas_add_test(common_xml_escape_test SOURCES xml_escape_test.cpp DEPS midas::common)
midas_add_test(common_yaml_node_test SOURCES yaml_node_test.cpp DEPS midas::common)
midas_add_test(common_named_registry_test SOURCES named_registry_test.cpp DEPS midas::common)
