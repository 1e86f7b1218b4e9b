# Widget and studio tests (QTest), run offscreen with settings in a temporary directory.
# The sample maps come from the synthetic drives of tests/core (header-only).

# Adds one QTest executable `name` registered as the CTest test studio.<name>:
#   waymark_add_qt_test(name sources... [TIMEOUT s])
# The timeout (default 120 s) must exceed the sum of the test's own waits (QSignalSpy::wait,
# QTRY_* at 5 s each, waitForStarted/Finished), so that a slow run fails with its own message.
function(waymark_add_qt_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "TIMEOUT" "")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE waymark_studio_lib Qt6::Test waymark_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
  target_compile_definitions(${name} PRIVATE WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME studio.${name} COMMAND ${name})
  set_tests_properties(studio.${name} PROPERTIES
    LABELS studio TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;WAYMARKD=$<TARGET_FILE:waymarkd>")
endfunction()

waymark_add_qt_test(widgets_test widgets_test.cpp)
waymark_add_qt_test(studio_test studio_test.cpp)
waymark_add_qt_test(robot_link_test robot_link_test.cpp TIMEOUT 420) # waits add up to ~325 s
add_dependencies(robot_link_test waymarkd)
waymark_add_qt_test(console_test console_test.cpp TIMEOUT 600) # ~520 s
add_dependencies(console_test waymarkd)
waymark_add_qt_test(tls_link_test tls_link_test.cpp TIMEOUT 300) # waits add up to ~230 s
add_dependencies(tls_link_test waymarkd)
waymark_add_qt_test(console_markers_test console_markers_test.cpp TIMEOUT 900) # waits add up to ~810 s
add_dependencies(console_markers_test waymarkd)
# Several robots in one studio: the Robots dock over two simulated robots.
waymark_add_qt_test(robots_dock_test robots_dock_test.cpp TIMEOUT 300)
add_dependencies(robots_dock_test waymarkd)
waymark_add_qt_test(code_sheet_test code_sheet_test.cpp)
waymark_add_qt_test(marker_map_view_test marker_map_view_test.cpp)
waymark_add_qt_test(read_back_test read_back_test.cpp TIMEOUT 240) # waits add up to ~100 s
waymark_add_qt_test(topo_map_view_test topo_map_view_test.cpp)
waymark_add_qt_test(wheel_guard_test wheel_guard_test.cpp)
waymark_add_qt_test(code_placement_test code_placement_test.cpp)

# translations/*.ts cover every tr() string of the studio and widgets, all translated.
add_test(NAME studio.translations_complete
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/translations_test.py
          --lupdate $<TARGET_FILE:Qt6::lupdate> --source-dir ${PROJECT_SOURCE_DIR})
set_tests_properties(studio.translations_complete PROPERTIES LABELS studio TIMEOUT 120)

# --lang really loads the compiled .qm files (from the resources): --help comes out translated,
# exit code 0, and not in English.
foreach(lang_case IN ITEMS "fr|éditeur de cartes et console de mission" "ja|地図エディタとミッションコンソール"
                           "en|map editor and mission console")
  string(REPLACE "|" ";" parts "${lang_case}")
  list(GET parts 0 lang)
  list(GET parts 1 expected)
  add_test(NAME studio.lang_${lang}_help
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lang_help_test.py
            --studio $<TARGET_FILE:waymark> --lang ${lang} --expect "${expected}")
  set_tests_properties(studio.lang_${lang}_help PROPERTIES LABELS studio TIMEOUT 60)
endforeach()

# The demo robot ends with the studio: after SIGTERM, SIGINT and SIGHUP (a clean quit that keeps
# the layout) and SIGKILL (parent-death signal).
foreach(sig IN ITEMS TERM INT HUP KILL)
  add_test(NAME studio.demo_child_ends_on_${sig}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/demo_child_test.py
            --studio $<TARGET_FILE:waymark> --daemon $<TARGET_FILE:waymarkd> --signal ${sig})
  set_tests_properties(studio.demo_child_ends_on_${sig} PROPERTIES LABELS studio TIMEOUT 240)
endforeach()

# The robot map grows in the studio while the demo robot learns (a real waymarkd).
waymark_add_qt_test(live_learning_test live_learning_test.cpp TIMEOUT 420) # waits up to 360 s
add_dependencies(live_learning_test waymarkd)
# The topological demo: exploration, the map in the dock, a branch clicked, the mission done.
waymark_add_qt_test(topo_demo_test topo_demo_test.cpp TIMEOUT 660) # waits up to 600 s
add_dependencies(topo_demo_test waymarkd)
