midas_add_test(supervisor_test
  SOURCES mission_test.cpp replan_test.cpp person_words_test.cpp queue_test.cpp
  DEPS midas::supervisor)
