midas_add_library(common
  SOURCES diagnostic.cpp files.cpp xml_escape.cpp yaml_node.cpp yaml_reader.cpp
  PRIVATE_DEPS ${MIDAS_LIBYAML})
