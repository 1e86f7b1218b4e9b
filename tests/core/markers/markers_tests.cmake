# Included from tests/CMakeLists.txt: the markers modality's tests, its simulator's included
# (head camera, step model in tests/core/sim).
waymark_add_test(markers_test core/markers/code_detector_test.cpp
  core/markers/code_read_check_test.cpp core/markers/code_text_test.cpp
  core/markers/codeword_symbol.cpp core/markers/code_pose_test.cpp
  core/markers/camera_calibration_test.cpp core/markers/code_render.cpp
  core/markers/encoder_round_trip_test.cpp core/markers/head_camera_test.cpp
  core/markers/code_corner_refiner_test.cpp
  core/sim/step_model_test.cpp core/markers/code_labels_test.cpp
  bench/marker_frames.cpp # the benchmark's rendered frames, for the false-read test
  LABEL slow TIMEOUT 600) # the 27 zxing images take ~20 s
target_include_directories(markers_test PRIVATE ${CMAKE_CURRENT_LIST_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/bench)

# `waymark-cli markers detect`, `markers sheet`, `markers plan` and `calibrate` run for real; markers_cli_test.py checks their
# output and exit statuses.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
foreach(case IN ITEMS detect_json_lines detect_unreadable_image detect_help calibrate_bad_input
                     sheet_pdf_pages sheet_bad_input sheet_help plan_world plan_bad_input
                     free_floor)
  add_test(NAME markers.cli.${case}
    COMMAND Python3::Interpreter -O ${CMAKE_CURRENT_LIST_DIR}/markers_cli_test.py
            --cli $<TARGET_FILE:waymark-cli> --data ${CMAKE_CURRENT_SOURCE_DIR}/data/markers
            ${case})
  set_tests_properties(markers.cli.${case} PROPERTIES LABELS "cli;markers;unit" TIMEOUT 60)
endforeach()

# The marker map: averaging, local/global maps, localization, paths, navigation, file format.
waymark_add_test(marker_map_test core/markers/head_geometry_test.cpp
  core/markers/code_averaging_test.cpp core/markers/global_map_test.cpp
  core/markers/map_adjustment_test.cpp core/markers/code_placement_test.cpp
  core/markers/marker_explorer_test.cpp
  core/markers/marker_localization_test.cpp core/markers/marker_path_test.cpp
  core/markers/marker_navigation_test.cpp core/markers/marker_map_io_test.cpp
  core/markers/observation_sweep_test.cpp core/markers/shortest_walk_test.cpp
  core/markers/free_space_test.cpp core/markers/link_spot_test.cpp
  core/markers/synthetic_marker_world.cpp)
target_include_directories(marker_map_test PRIVATE ${CMAKE_CURRENT_LIST_DIR})

# The markers scenario: its format and a small whole run from rendered frames.
waymark_add_test(markers_scenario_test core/markers/markers_scenario_test.cpp
  LABEL pipeline TIMEOUT 600)
