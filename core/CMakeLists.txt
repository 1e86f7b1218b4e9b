# waymark_core: the Qt-free library holding every algorithm, the simulator and the formats.
add_library(waymark_core STATIC
  io/input_error.cpp
  io/json_file.cpp
  io/json_fields.cpp
  io/world.cpp
  io/scenario.cpp
  io/markers_scenario.cpp
  io/robot_map_io.cpp
  sim/odometry_model.cpp
  sim/diff_drive.cpp
  sim/corridor_graph.cpp
  sim/autopilot.cpp
  sim/camera_model.cpp
  sim/ceiling_camera.cpp
  sim/learning_run.cpp
  lights/light_detector.cpp
  lights/pixel_ratio.cpp
  lights/robot_map.cpp
  lights/robot_map_builder.cpp
  sim/learning_evaluation.cpp
  io/sha256.cpp
  sim/scenario_runner.cpp
  sim/user_map_evaluation.cpp
  sim/route_from_via.cpp
  sim/route_drive.cpp
  sim/light_faults.cpp
  sim/scenario_sweep.cpp
  sim/local_pose_error.cpp
  sim/markers_scenario_runner.cpp
  sim/corridor_walls.cpp
  sim/code_render.cpp
  sim/chessboard_render.cpp
  sim/head_camera.cpp
  sim/step_model.cpp
  io/user_map_io.cpp
  io/geojson_export.cpp
  lights/loop_closing.cpp
  lights/least_squares_user_map.cpp
  route/route_io.cpp
  route/instance_graph.cpp
  route/route_conversion.cpp
  route/local_view.cpp
  nav/pose_estimator.cpp
  nav/light_correction.cpp
  nav/light_localizer.cpp
  nav/segment_tracker.cpp
  nav/mission_executor.cpp
  robot/sim_backend.cpp
  robot/robot_runtime.cpp
  robot/scenario_runtime_config.cpp
  protocol/frame_codec.cpp
  protocol/messages.cpp
  markers/code_detector.cpp markers/code_read_check.cpp markers/code_encoder.cpp markers/head_geometry.cpp markers/code_corner_refiner.cpp markers/code_pose.cpp markers/camera_calibration.cpp
  markers/code_averaging.cpp
  markers/local_map.cpp
  markers/global_map.cpp
  markers/marker_map_edit.cpp
  markers/marker_localization.cpp
  markers/marker_path.cpp
  markers/marker_navigation.cpp
  markers/marker_map_io.cpp
  markers/observation_sweep.cpp
  markers/marker_mission.cpp
  markers/code_labels.cpp
)
find_package(Threads REQUIRED) # scenario sweeps run in parallel
target_include_directories(waymark_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS} Boost::headers
  PRIVATE waymark_warnings PkgConfig::DMTX OpenSSL::Crypto Threads::Threads)
target_include_directories(waymark_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
