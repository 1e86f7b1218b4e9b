# waymark-load: the soak (load_run.hpp). The short form runs as a test; the 30-minute soak is
# the same program with other numbers (docs/testing.md "Soak").
add_executable(waymark-load main.cpp load_connection.cpp load_run.cpp)
target_link_libraries(waymark-load PRIVATE waymark_core waymark_app_common Qt6::Core Qt6::Network
  waymark_warnings)
add_dependencies(waymark-load waymarkd)

add_test(NAME load.short
  COMMAND waymark-load --daemon $<TARGET_FILE:waymarkd>
    --scenario ${PROJECT_SOURCE_DIR}/tests/cli/data/tiny.scenario.json
    --observers 20 --duration 30 --reconnect-mean 10 --report ${CMAKE_CURRENT_BINARY_DIR}/load-short.json)
set_tests_properties(load.short PROPERTIES LABELS "daemon;load" TIMEOUT 300)
