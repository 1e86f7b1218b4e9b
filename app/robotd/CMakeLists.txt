# waymarkd: a thin main over waymark_robotd_lib (Qt event loop + TCP server around core/robot).
add_library(waymark_robotd_lib STATIC
  daemon_options.cpp
  daemon_config.cpp
  state_store.cpp
  robot_server.cpp
  client_session.cpp
  tls_server.cpp
)
target_include_directories(waymark_robotd_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_robotd_lib PUBLIC waymark_sim waymark_app_common Qt6::Core Qt6::Network PRIVATE waymark_warnings)

add_executable(waymarkd main.cpp)
target_link_libraries(waymarkd PRIVATE waymark_robotd_lib waymark_warnings)
install(TARGETS waymarkd RUNTIME DESTINATION bin COMPONENT robot)
