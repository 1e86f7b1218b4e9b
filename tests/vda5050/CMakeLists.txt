# waymark-vda5050 against a real mosquitto (started by each case on a loopback port) and a
# simulated waymarkd whose lights map each case learns first (fleet_harness.py). Every message
# the bridge publishes is validated with the VDA 5050 2.0.0 schemas (tests/data/vda5050-2.0, copied unchanged).
# Debian's python3: it has the packages the tests import (python3-paho-mqtt,
# python3-jsonschema), whatever other Python comes first on PATH.
find_program(WAYMARK_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(MOSQUITTO_EXECUTABLE mosquitto PATHS /usr/sbin REQUIRED)
set(WAYMARK_VDA5050_SCHEMAS "${PROJECT_SOURCE_DIR}/tests/data/vda5050-2.0" CACHE PATH
    "The VDA 5050 2.0.0 JSON schemas")
set(WAYMARK_VDA5050_CASES
  order_drives_to_last_node order_update_extends cancel_stops pause_and_resume unreachable_node_rejected
  instant_requests broker_restart_mid_order robot_link_lost_mid_order tls_and_credentials
  shutdown_offline last_will)
foreach(case IN LISTS WAYMARK_VDA5050_CASES)
  add_test(NAME vda5050.${case}
    COMMAND ${WAYMARK_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bridge_test.py
      --mosquitto ${MOSQUITTO_EXECUTABLE} --daemon $<TARGET_FILE:waymarkd>
      --bridge $<TARGET_FILE:waymark-vda5050> --cli $<TARGET_FILE:waymark-cli>
      --schemas ${WAYMARK_VDA5050_SCHEMAS}
      --scenario ${PROJECT_SOURCE_DIR}/resources/scenarios/grid.scenario.json ${case})
  set_tests_properties(vda5050.${case} PROPERTIES LABELS fleet TIMEOUT 900)
endforeach()

# The order -> drive -> state cycle on every other lights sample (grid runs it above).
foreach(sample dark-stretch ladder nested outback teering tsukuba)
  add_test(NAME vda5050.order_cycle.${sample}
    COMMAND ${WAYMARK_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bridge_test.py
      --mosquitto ${MOSQUITTO_EXECUTABLE} --daemon $<TARGET_FILE:waymarkd>
      --bridge $<TARGET_FILE:waymark-vda5050> --cli $<TARGET_FILE:waymark-cli>
      --schemas ${WAYMARK_VDA5050_SCHEMAS}
      --scenario ${PROJECT_SOURCE_DIR}/resources/scenarios/${sample}.scenario.json
      order_drives_to_last_node)
  set_tests_properties(vda5050.order_cycle.${sample} PROPERTIES LABELS fleet TIMEOUT 900)
endforeach()

# The command line (Qt-only, no broker).
add_executable(bridge_options_test bridge_options_test.cpp)
target_link_libraries(bridge_options_test PRIVATE waymark_vda5050_lib GTest::gtest_main waymark_warnings)
target_compile_definitions(bridge_options_test PRIVATE WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bridge_options_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 60)

# The fleet simulation script (tools/fleet_sim.py) end to end with two robots: both orders
# complete (its exit status).
add_test(NAME vda5050.fleet_sim_two_robots
  COMMAND ${WAYMARK_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/fleet_sim.py --robots 2
    --build ${CMAKE_BINARY_DIR} --mosquitto ${MOSQUITTO_EXECUTABLE})
set_tests_properties(vda5050.fleet_sim_two_robots PROPERTIES LABELS fleet TIMEOUT 900)
