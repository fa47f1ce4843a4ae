cmake_minimum_required(VERSION 3.25)
project(midas VERSION 0.1.0 DESCRIPTION "Assistive robot that writes its own scenarios" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIDAS_BUILD_TESTS "Build the tests" ON)
option(MIDAS_BUILD_BENCH "Build the benchmark programs" ON)
option(MIDAS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MIDAS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MIDAS_STATIC_CLI "Link the midas command fully statically: no dynamic loader's work at each start (issue 2)" ON)
if(MIDAS_SANITIZE OR MIDAS_FUZZ)
  set(MIDAS_STATIC_CLI OFF)  # the sanitizers' runtimes are shared libraries
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MidasTargets)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(pugixml REQUIRED)
# The third-party libraries as the static archives Debian ships, so that `midas` can be linked
# fully statically and start without the dynamic loader's work (issue 2, docs/cli.md).
find_library(MIDAS_LIBYAML_ARCHIVE NAMES libyaml.a REQUIRED)  # libyaml-dev: the YAML parser
find_library(MIDAS_PNG_ARCHIVE NAMES libpng16.a REQUIRED)
find_library(MIDAS_Z_ARCHIVE NAMES libz.a REQUIRED)
set(MIDAS_PUGIXML pugixml::static)
set(MIDAS_LIBYAML ${MIDAS_LIBYAML_ARCHIVE})
set(MIDAS_PNG ${MIDAS_PNG_ARCHIVE} ${MIDAS_Z_ARCHIVE} m)

# Stages in dependency order: each may use only those listed before it.
set(MIDAS_STAGES common plan pddl planner scenario translate exec world robot package mqtt supervisor server)
add_subdirectory(src)

if(MIDAS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MIDAS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MIDAS_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/midasConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/midasConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/midas)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/midasConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT midasTargets NAMESPACE midas:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/midas)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/midasConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/midasConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/midas)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/midas/examples)
