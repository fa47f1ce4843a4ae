# Shared settings for every midas target: warnings, sanitizers, and one function that declares
# a stage library so that each stage's CMakeLists.txt stays a few lines long.

# GCC 12 reports false -Wmaybe-uninitialized and -Wrestrict warnings inside std::string (GCC bugs
# 105562 and 105329).
set(MIDAS_WARNINGS -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
if(MIDAS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# midas_add_library(<stage> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Creates midas_<stage> (alias midas::<stage>, exported as midas::<stage>). Headers live beside the
# sources in src/<stage>/ and are included as "<stage>/file.hpp"; they install to include/midas/<stage>.
function(midas_add_library stage)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target midas_${stage})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(midas::${stage} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${stage} POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE ${MIDAS_WARNINGS})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/midas>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  install(TARGETS ${target} EXPORT midasTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/midas/${stage}
    FILES_MATCHING PATTERN "*.hpp")
endfunction()

if(MIDAS_FUZZ)
  # Coverage instrumentation for every library; the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
