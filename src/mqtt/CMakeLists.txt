# Components as services over MQTT (issue 8): libmosquitto from Debian, found with pkg-config. The
# library is linked by its full path so that the exported target needs no pkg-config on the
# consumer's side.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED libmosquitto)
find_library(MIDAS_MOSQUITTO_LIBRARY NAMES mosquitto HINTS ${MOSQUITTO_LIBRARY_DIRS} REQUIRED)
midas_add_library(mqtt
  SOURCES broker.cpp client.cpp protocol.cpp component_node.cpp remote_robot.cpp mqtt_link.cpp
  DEPS midas::robot midas::world midas::exec midas::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json
               # Left out of a program that sets MIDAS_WITHOUT_MQTT: `midas`, which takes only the
               # broker settings' checks from here and hands MQTT work to midas-net (issue 2).
               $<$<NOT:$<BOOL:$<TARGET_PROPERTY:MIDAS_WITHOUT_MQTT>>>:${MIDAS_MOSQUITTO_LIBRARY}>)
target_include_directories(midas_mqtt PRIVATE ${MOSQUITTO_INCLUDE_DIRS})
