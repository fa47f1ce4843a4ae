include(GoogleTest)
# midas_add_test(<name> SOURCES ... DEPS ...): one GoogleTest binary, its tests registered with ctest.
# Tests run from the source tree so that fixtures are found as tests/data/...
function(midas_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${MIDAS_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MIDAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MIDAS_BINARY="$<TARGET_FILE:midas>")
  add_dependencies(${name} midas)
  # Route files (world/route_cache.hpp) in the build tree, not in the user's ~/.cache.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "MIDAS_ROUTE_CACHE=${CMAKE_BINARY_DIR}/route-cache")
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
