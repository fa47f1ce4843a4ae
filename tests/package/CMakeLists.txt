midas_add_test(package_names_test SOURCES names_test.cpp DEPS midas::package)
midas_add_test(package_test SOURCES requests_test.cpp phrasing_test.cpp description_test.cpp check_test.cpp words_test.cpp DEPS midas::package)
# The problems SAM's package gives, planned by midas's planner: linked in the test only.
midas_add_test(package_sam_problem_test SOURCES sam_problem_test.cpp DEPS midas::package midas::planner)
