# Helpers shared by tests and benchmarks (a real daemon as a child process).
add_library(waymark_test_support STATIC daemon_child.cpp)
target_include_directories(waymark_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_test_support PRIVATE waymark_warnings)
