# waymarkd started for real and driven over TCP by a Python client written from
# docs/protocol.md (waymark_client.py). One CTest test per case.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(WAYMARK_DAEMON_CASES
  garbage_bytes oversized_length invalid_json unknown_type request_before_hello
  second_controller_busy observer_forbidden token_required wrong_checksum map_mismatch
  not_at_start controller_disconnect_stops twenty_observers full_mission cli_scenario_over_tcp
  whole_or_nothing error_codes controller_loss_aborts sim_bad_scenario
  converted_mission_with_report mission_read_back state_survives_restart config_file
  client_limit hello_timeout slow_observer_dropped tls_session tls_refusal tls_pinning tls_options)
foreach(case IN LISTS WAYMARK_DAEMON_CASES)
  add_test(NAME daemon.${case}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/daemon_test.py
      --daemon $<TARGET_FILE:waymarkd> --cli $<TARGET_FILE:waymark-cli>
      --scenario ${PROJECT_SOURCE_DIR}/tests/cli/data/tiny.scenario.json ${case})
  # Above the longest case's own waits (full_mission: learning 300 s + mission 300 s), so a
  # slow run fails with the case's message, not CTest's.
  set_tests_properties(daemon.${case} PROPERTIES LABELS daemon TIMEOUT 720)
endforeach()

# The markers modality over TCP, on a small corridor scenario (6 images per code).
add_test(NAME daemon.markers_mission
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/daemon_test.py
    --daemon $<TARGET_FILE:waymarkd> --cli $<TARGET_FILE:waymark-cli>
    --scenario ${PROJECT_SOURCE_DIR}/tests/data/markers_scenarios/corridor-mini.scenario.json
    markers_mission)
# Its waits add up to 900 s (4 x 60 + 600 + 60): the TIMEOUT is above them.
set_tests_properties(daemon.markers_mission PROPERTIES LABELS "daemon;slow" TIMEOUT 1020)

# The topological modality over TCP: autonomous exploration, map.get, a localisation mission.
add_test(NAME daemon.topo_exploration
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/daemon_test.py
    --daemon $<TARGET_FILE:waymarkd> --cli $<TARGET_FILE:waymark-cli>
    --scenario ${PROJECT_SOURCE_DIR}/resources/scenarios/topo-loop.scenario.json
    topo_exploration)
set_tests_properties(daemon.topo_exploration PROPERTIES LABELS "daemon;slow" TIMEOUT 720)

# Everything the daemon sends over whole sessions of each modality, read with core/protocol's
# parser and written back byte for byte (daemon_traffic_test.cpp).
add_executable(daemon_traffic_test daemon_traffic_test.cpp)
target_link_libraries(daemon_traffic_test PRIVATE waymark_core waymark_cli_lib
  waymark_test_support GTest::gtest_main waymark_warnings)
target_compile_definitions(daemon_traffic_test PRIVATE WAYMARKD_PATH="$<TARGET_FILE:waymarkd>"
  WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(daemon_traffic_test waymarkd)
gtest_discover_tests(daemon_traffic_test DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS daemon TIMEOUT 600)
