# Redland (librdf), with rasqal for SPARQL and raptor for Turtle, as the static archives Debian 12
# ships (librdf0-dev, librasqal3-dev, libraptor2-dev), so that `midas` stays fully static
# (docs/home-graph.md, "Linking"). Defines:
#   Redland_FOUND
#   REDLAND_INCLUDE_DIRS  redland.h, rasqal.h and raptor2.h
#   REDLAND_ARCHIVES      the archives in link order: librdf, librasqal, libraptor2 and the archives
#                         of what they call (libxml2 with ICU, lzma and zlib; yajl; gmp; uuid;
#                         mhash; Berkeley DB)
# Three libraries they call have no static archive in Debian 12, or none whose own dependencies all
# have one: libcurl (raptor fetches URIs with it), libxslt (raptor's GRDDL parser) and libltdl
# (librdf loads storage plugins with it). src/world/rdf_shims.cpp answers their calls with
# failures: the home graph fetches nothing, transforms nothing and loads no plugin.
find_path(REDLAND_INCLUDE_DIR redland.h)
find_path(RASQAL_INCLUDE_DIR rasqal.h PATH_SUFFIXES rasqal)
find_path(RAPTOR2_INCLUDE_DIR raptor2.h PATH_SUFFIXES raptor2)

set(_redland_archives rdf rasqal raptor2 xml2 icuuc icudata lzma z yajl_s gmp uuid mhash db)
set(REDLAND_ARCHIVES)
set(_redland_missing)
foreach(_lib IN LISTS _redland_archives)
  find_library(REDLAND_${_lib}_ARCHIVE NAMES lib${_lib}.a)
  if(REDLAND_${_lib}_ARCHIVE)
    list(APPEND REDLAND_ARCHIVES ${REDLAND_${_lib}_ARCHIVE})
  else()
    list(APPEND _redland_missing REDLAND_${_lib}_ARCHIVE)
  endif()
endforeach()
# ICU's and libxml2's C++/threads/dl parts come from the toolchain.
list(APPEND REDLAND_ARCHIVES stdc++ m pthread dl)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Redland
  REQUIRED_VARS REDLAND_INCLUDE_DIR RASQAL_INCLUDE_DIR RAPTOR2_INCLUDE_DIR ${_redland_missing}
  REASON_FAILURE_MESSAGE "scripts/setup installs librdf0-dev, librasqal3-dev, libmhash-dev, libdb5.3-dev")
set(REDLAND_INCLUDE_DIRS ${REDLAND_INCLUDE_DIR} ${RASQAL_INCLUDE_DIR} ${RAPTOR2_INCLUDE_DIR})
mark_as_advanced(REDLAND_INCLUDE_DIR RASQAL_INCLUDE_DIR RAPTOR2_INCLUDE_DIR)
