# The Qt client of the robot protocol (RobotLink): the studio's link to waymarkd, shared with
# the VDA 5050 bridge. Qt Core and Network only.
add_library(waymark_robot_link STATIC robot_link.hpp robot_link.cpp)
target_include_directories(waymark_robot_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_robot_link PUBLIC waymark_protocol Qt6::Core Qt6::Network
  PRIVATE waymark_warnings)
