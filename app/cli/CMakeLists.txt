# waymark-cli: a thin main over waymark_cli_lib, which the tests link.
add_library(waymark_cli_lib STATIC
  cli_args.cpp
  cli_app.cpp
  learn_command.cpp
  scenario_command.cpp
  correct_command.cpp
  route_command.cpp
  export_command.cpp
  robot_client.cpp
  tls_channel.cpp
  robot_access.cpp
  robot_command.cpp
  remote_scenario.cpp
  markers_command.cpp calibrate_command.cpp
  markers_sheet_command.cpp
  markers_plan_command.cpp
  markers_free_floor_command.cpp
)
target_include_directories(waymark_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_cli_lib PUBLIC waymark_core PRIVATE OpenSSL::SSL waymark_code_sheet waymark_app_common Qt6::Core waymark_warnings)

add_executable(waymark-cli main.cpp)
target_link_libraries(waymark-cli PRIVATE waymark_cli_lib waymark_warnings)
install(TARGETS waymark-cli RUNTIME DESTINATION bin COMPONENT tools)
