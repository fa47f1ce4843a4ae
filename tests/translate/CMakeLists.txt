midas_add_test(translate_library_test SOURCES handler_library_test.cpp DEPS midas::translate)
midas_add_test(translate_test SOURCES translator_test.cpp DEPS midas::translate)
midas_add_test(translate_cli_test SOURCES cli_test.cpp DEPS midas::common)
