find_package(GTest REQUIRED)
include(GoogleTest)

# Adds one GoogleTest executable linked to waymark_core, its cases registered with CTest:
#   waymark_add_test(name sources... [LABEL unit|pipeline|slow] [TIMEOUT s])
# The label defaults to "unit", the timeout (per case) to 120 s; executables holding a case
# that drives a whole scenario are "slow" (or "pipeline") with 600 s.
function(waymark_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "TIMEOUT;LABEL" "")
  set(ARG_LABELS ${ARG_LABEL})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE waymark_core GTest::gtest_main waymark_warnings)
  target_compile_definitions(${name} PRIVATE
    WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WAYMARK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # One label: gtest_discover_tests splits a list value into separate properties.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${ARG_LABELS} TIMEOUT ${ARG_TIMEOUT})
endfunction()

waymark_add_test(geometry_test core/geometry/pose2_test.cpp)
waymark_add_test(io_test core/io/world_test.cpp core/io/scenario_test.cpp core/io/json_file_test.cpp
  core/io/golden_test.cpp)
waymark_add_test(sim_test core/sim/odometry_model_test.cpp core/sim/autopilot_test.cpp
  core/sim/ceiling_camera_test.cpp core/sim/user_map_evaluation_test.cpp)
# Evaluation: the pose error against the map near the robot.
target_sources(sim_test PRIVATE core/sim/local_pose_error_test.cpp core/sim/light_faults_test.cpp
  core/sim/sim_backend_test.cpp) # sim_backend: the truth trace a long daemon trims
waymark_add_test(lights_test core/lights/light_detector_test.cpp core/lights/pixel_ratio_test.cpp
  core/lights/robot_map_test.cpp core/lights/loop_closing_test.cpp
  core/lights/least_squares_user_map_test.cpp)
target_include_directories(lights_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
waymark_add_test(topo_test core/topo/corridor_classifier_test.cpp core/topo/depth_curve_test.cpp
  core/topo/curve_segmentation_test.cpp core/topo/corridor_features_test.cpp
  core/topo/centre_line_controller_test.cpp core/topo/obstacle_test.cpp core/topo/depth_scene.cpp)
waymark_add_test(topo_map_test core/topo/topo_explorer_test.cpp) # maps, belief, loop closing
waymark_add_test(topo_scenario_test core/topo/topo_scenario_test.cpp LABEL slow TIMEOUT 900)
waymark_add_test(pipeline_test core/pipeline/learning_pipeline_test.cpp
  core/pipeline/real_odometry_test.cpp LABEL pipeline TIMEOUT 600)
waymark_add_test(route_test core/route/route_conversion_test.cpp core/route/local_view_test.cpp
  core/route/route_io_test.cpp LABEL slow TIMEOUT 600) # TsukubaScenario drives the sample
target_include_directories(route_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
waymark_add_test(route_health_test core/route/route_health_test.cpp) # landmark gaps (paper §6)
waymark_add_test(nav_test core/nav/pose_estimator_test.cpp core/nav/navigation_test.cpp
  core/nav/mission_executor_test.cpp
  core/nav/light_correction_test.cpp LABEL slow TIMEOUT 600) # LadderNavigation drives
waymark_add_test(robot_test core/robot/robot_runtime_test.cpp
  core/robot/robot_runtime_markers_test.cpp LABEL slow TIMEOUT 600)
waymark_add_test(modality_seam_test core/robot/modality_seam_test.cpp)
# What a restart keeps: every modality's map and missions (robot/runtime_state).
waymark_add_test(runtime_state_test core/robot/runtime_state_test.cpp
  core/markers/synthetic_marker_world.cpp)
target_include_directories(runtime_state_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/markers)
waymark_add_test(protocol_test core/protocol/frame_codec_test.cpp core/protocol/messages_test.cpp
  core/protocol/learn_events_test.cpp core/protocol/tls_test.cpp)
include(core/markers/markers_tests.cmake) # markers_test (GoogleTest) and the markers CLI tests

if(WAYMARK_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
add_subdirectory(support) # a real daemon as a child process
add_subdirectory(cli)
add_subdirectory(layers) # the core layer order (check_layers.py)
add_subdirectory(daemon)
if(WAYMARK_BUILD_VDA5050)
  add_subdirectory(vda5050) # the fleet bridge with a real broker
endif()
add_subdirectory(load) # waymark-load: the soak, and its short form as a test
add_subdirectory(fuzz) # the parsers under libFuzzer, or their corpora replayed
if(WAYMARK_BUILD_STUDIO)
  add_subdirectory(packaging) # the Debian packages, built and checked (needs the studio)
endif()

if(WAYMARK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# VDA 5050: orders by the spec's rules, routes from user-map nodes, the published messages.
waymark_add_test(vda5050_test core/vda5050/vda5050_test.cpp)
target_include_directories(vda5050_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
