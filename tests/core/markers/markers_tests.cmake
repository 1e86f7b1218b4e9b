# Included from tests/CMakeLists.txt: the markers modality's tests.
waymark_add_test(markers_test core/markers/code_detector_test.cpp core/markers/code_pose_test.cpp
  core/markers/camera_calibration_test.cpp core/markers/code_render.cpp
  core/markers/code_labels_test.cpp)
target_include_directories(markers_test PRIVATE ${CMAKE_CURRENT_LIST_DIR})

# `waymark-cli markers detect`, `markers sheet` and `calibrate` run for real; markers_cli_test.py checks their
# output and exit statuses.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
foreach(case IN ITEMS detect_json_lines detect_unreadable_image detect_help calibrate_bad_input
                     sheet_pdf_pages sheet_bad_input sheet_help)
  add_test(NAME markers.cli.${case}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_LIST_DIR}/markers_cli_test.py
            --cli $<TARGET_FILE:waymark-cli> --data ${CMAKE_CURRENT_SOURCE_DIR}/data/markers
            ${case})
  set_tests_properties(markers.cli.${case} PROPERTIES LABELS "cli;markers" TIMEOUT 60)
endforeach()
