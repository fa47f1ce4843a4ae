midas_add_test(common_files_test SOURCES files_test.cpp DEPS midas::common)
midas_add_test(common_huge_pages_test SOURCES huge_pages_test.cpp DEPS midas::common)
