# core: Qt-free libraries, one target per layer, bottom up (docs/architecture.md). A layer links
# only the layers below it, and tests/layers/check_layers.py fails on an include against the
# order. waymark_core gathers them all for the apps and tests.
find_package(Threads REQUIRED) # scenario sweeps run in parallel

# Adds layer `name` (waymark_<name>) from its sources, linking the layers it builds on.
function(waymark_core_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;USES;PRIVATE")
  add_library(waymark_${name} STATIC ${ARG_SOURCES})
  target_include_directories(waymark_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(waymark_${name} SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(waymark_${name} PUBLIC ${ARG_USES} PRIVATE waymark_warnings ${ARG_PRIVATE})
endfunction()

# geometry is headers only (Pose2, angles).
add_library(waymark_geometry INTERFACE)
target_include_directories(waymark_geometry INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_geometry INTERFACE Eigen3::Eigen)

waymark_core_layer(base
  SOURCES
    base/input_error.cpp
    base/json_fields.cpp
    base/json_file.cpp
    base/sha256.cpp
    base/tls_identity.cpp
  USES Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS} Boost::headers
  PRIVATE OpenSSL::Crypto)

waymark_core_layer(camera
  SOURCES
    camera/camera_calibration.cpp
    camera/camera_model.cpp
  USES waymark_base)

waymark_core_layer(lights
  SOURCES
    lights/least_squares_user_map.cpp
    lights/light_detector.cpp
    lights/loop_closing.cpp
    lights/pixel_ratio.cpp
    lights/robot_map.cpp
    lights/robot_map_builder.cpp
    lights/robot_map_io.cpp
    lights/user_map_io.cpp
  USES waymark_camera waymark_geometry)

waymark_core_layer(markers
  SOURCES
    markers/code_averaging.cpp
    markers/code_pose_fit.cpp
    markers/link_spot.cpp
    markers/code_corner_refiner.cpp
    markers/code_detector.cpp
    markers/code_encoder.cpp
    markers/code_labels.cpp
    markers/code_placement.cpp
    markers/code_visibility.cpp
    markers/free_space.cpp
    markers/code_pose.cpp
    markers/code_read_check.cpp
    markers/code_rectify.cpp
    markers/code_text.cpp
    markers/global_map.cpp
    markers/map_adjustment.cpp
    markers/head_geometry.cpp
    markers/local_map.cpp
    markers/marker_explorer.cpp
    markers/marker_localization.cpp
    markers/marker_map_edit.cpp
    markers/marker_map_io.cpp
    markers/marker_mission.cpp
    markers/marker_navigation.cpp
    markers/marker_path.cpp
    markers/observation_sweep.cpp
  USES waymark_camera waymark_geometry
  PRIVATE PkgConfig::DMTX)

# The topological modality's algorithms (corridor classification, topological maps); a peer of
# lights and markers.
waymark_core_layer(topo
  SOURCES
    topo/centre_line_controller.cpp
    topo/corridor_classifier.cpp
    topo/corridor_features.cpp
    topo/corridor_types.cpp
    topo/curve_segmentation.cpp
    topo/depth_curve.cpp
    topo/obstacle_detector.cpp
    topo/topo_belief.cpp
    topo/topo_explorer.cpp
    topo/corridor_driver.cpp
    topo/topo_map.cpp
    topo/topo_map_io.cpp
    topo/topo_mission.cpp
    topo/topo_planner.cpp
  USES waymark_camera waymark_geometry Boost::headers)

waymark_core_layer(route
  SOURCES
    route/geojson_export.cpp
    route/instance_graph.cpp
    route/local_view.cpp
    route/route_conversion.cpp
    route/route_health.cpp
    route/route_io.cpp
  USES waymark_lights)

waymark_core_layer(nav
  SOURCES
    nav/light_correction.cpp
    nav/light_localizer.cpp
    nav/mission_executor.cpp
    nav/pose_estimator.cpp
    nav/segment_tracker.cpp
  USES waymark_route)

waymark_core_layer(protocol
  SOURCES
    protocol/frame_codec.cpp
    protocol/known_robots.cpp
    protocol/learn_events.cpp
    protocol/messages.cpp
  USES waymark_base)

# VDA 5050 (the fleet interface): orders checked and kept by the spec's rules, turned into
# Waymark routes on the user map, and the messages a vehicle publishes (app/vda5050).
waymark_core_layer(vda5050
  SOURCES
    vda5050/order_book.cpp
    vda5050/order_route.cpp
    vda5050/vda_error.cpp
    vda5050/vda_messages.cpp
    vda5050/vda_order.cpp
  USES waymark_route)

waymark_core_layer(robot
  SOURCES
    robot/lights_modality.cpp
    robot/markers_modality.cpp
    robot/modality.cpp
    robot/robot_runtime.cpp
    robot/runtime_state.cpp
    robot/topo_modality.cpp
  USES waymark_nav waymark_markers waymark_topo waymark_protocol)

waymark_core_layer(sim
  SOURCES
    sim/autopilot.cpp
    sim/ceiling_camera.cpp
    sim/chessboard_render.cpp
    sim/code_render.cpp
    sim/corridor_graph.cpp
    sim/corridor_topology.cpp
    sim/code_placement_world.cpp
    sim/corridor_walls.cpp
    sim/depth_camera.cpp
    sim/diff_drive.cpp
    sim/head_camera.cpp
    sim/light_faults.cpp
    sim/light_truth.cpp
    sim/local_pose_error.cpp
    sim/markers_scenario.cpp
    sim/odometry_model.cpp
    sim/scenario.cpp
    sim/scenario_runtime_config.cpp
    sim/sim_backend.cpp
    sim/step_model.cpp
    sim/topo_scenario.cpp
    sim/wall_raycast.cpp
    sim/world.cpp
  USES waymark_robot)

# Evaluation: the scenario runners (the daemon's runtime on the simulated robot), sweeps and the
# figures measured against ground truth; what `waymark-cli scenario` reports.
waymark_core_layer(eval
  SOURCES
    eval/learning_evaluation.cpp
    eval/learning_run.cpp
    eval/markers_scenario_runner.cpp
    eval/shortest_walk.cpp
    eval/route_drive.cpp
    eval/route_from_via.cpp
    eval/scenario_runner.cpp
    eval/scenario_sweep.cpp
    eval/topo_scenario_runner.cpp
    eval/topo_sweep.cpp
    eval/user_map_evaluation.cpp
  USES waymark_sim
  PRIVATE Threads::Threads)


add_library(waymark_core INTERFACE)
target_link_libraries(waymark_core INTERFACE waymark_eval waymark_vda5050)
