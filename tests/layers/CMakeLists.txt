# The core layer order (docs/architecture.md), checked on the real tree, and shown to fail on a
# fixture tree whose lights layer includes the simulator.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layers.core
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          ${PROJECT_SOURCE_DIR}/core)
add_test(NAME layers.catches_an_include_up
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/core)
set_tests_properties(layers.core PROPERTIES LABELS unit TIMEOUT 60)
# Exit 1 with every offence named: the include up (from core's root, in brackets, relative),
# and Qt in core; a library header (opencv2) is none.
set_tests_properties(layers.catches_an_include_up PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION
  "lights/detector.hpp:6: layer 'lights' includes \"sim/world.hpp\" \\('sim' is above 'lights'\\).*lights/detector.hpp:8: layer 'lights' includes <sim/world.hpp>.*lights/detector.hpp:9: layer 'lights' includes \"../sim/world.hpp\".*sim/world.hpp:5: core includes Qt <QString>.*4 include")
# The runtime names no modality; the daemon has no dynamic_cast (check_seams.py).
add_test(NAME layers.seams
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_seams.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.seams PROPERTIES LABELS unit TIMEOUT 60)
# ... and shown to fail on a fixture tree with one offence of each kind, comments excepted.
add_test(NAME layers.seams_catch_a_cast
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_seams.py
          ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_seams)
set_tests_properties(layers.seams_catch_a_cast PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION
  "robot_runtime.hpp:4: the runtime names a modality.*session.cpp:3: casts down.*runner.cpp:3: casts down.*runner.cpp:4: builds event.learn by hand.*4 offence")
