find_package(PNG REQUIRED)
find_package(Redland REQUIRED)  # cmake/FindRedland.cmake
# What Redland calls in libcurl, libxslt and libltdl, answered by failures (rdf_shims.cpp): linked
# after Redland's archives, so that only their calls are answered from it.
add_library(midas_rdf_shims STATIC rdf_shims.cpp)
set_target_properties(midas_rdf_shims PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME rdf_shims)
target_compile_options(midas_rdf_shims PRIVATE ${MIDAS_WARNINGS})
install(TARGETS midas_rdf_shims EXPORT midasTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

midas_add_library(world
  SOURCES world_model.cpp occupancy_map.cpp route.cpp world_file.cpp connectivity.cpp render.cpp
          home_graph.cpp binding.cpp route_cache.cpp
  DEPS midas::common midas::pddl
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${MIDAS_PNG} ${REDLAND_ARCHIVES} midas_rdf_shims)
target_include_directories(midas_world PRIVATE ${PNG_INCLUDE_DIRS} ${REDLAND_INCLUDE_DIRS})
