# waymark-vda5050: a thin main over waymark_vda5050_lib (the MQTT client, the bridge and its
# options); the translation of orders and states is Qt-free, in core/vda5050.
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)

add_library(waymark_vda5050_lib STATIC
  mqtt_client.hpp mqtt_client.cpp
  bridge.hpp bridge.cpp
  bridge_options.hpp bridge_options.cpp
)
target_include_directories(waymark_vda5050_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_vda5050_lib
  PUBLIC waymark_vda5050 waymark_robot_link waymark_app_common Qt6::Core Qt6::Network
         PkgConfig::MOSQUITTO
  PRIVATE waymark_warnings)

add_executable(waymark-vda5050 main.cpp)
target_link_libraries(waymark-vda5050 PRIVATE waymark_vda5050_lib waymark_warnings)
install(TARGETS waymark-vda5050 RUNTIME DESTINATION bin COMPONENT robot)
