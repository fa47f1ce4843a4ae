midas_add_test(package_test SOURCES requests_test.cpp description_test.cpp check_test.cpp DEPS midas::package)
