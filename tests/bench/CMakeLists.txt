# waymark-bench: Google Benchmark cases for per-frame work. Built by default (WAYMARK_BUILD_BENCH)
# so that it keeps compiling, but never registered with CTest: speed is not asserted in tests.
find_package(benchmark REQUIRED)

add_executable(waymark-bench light_detection_bench.cpp close_loops_bench.cpp protocol_bench.cpp
  marker_detection_bench.cpp marker_frames.cpp topo_bench.cpp)
if(WAYMARK_BUILD_STUDIO)
  target_sources(waymark-bench PRIVATE studio_render_bench.cpp)
  target_link_libraries(waymark-bench PRIVATE waymark_widgets Qt6::Widgets)
endif()
# close_loops_bench.cpp generates its maps with the tests' tests/core/lights/synthetic_maps.hpp.
target_include_directories(waymark-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_compile_definitions(waymark-bench PRIVATE WAYMARKD_PATH="$<TARGET_FILE:waymarkd>"
  WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(waymark-bench PRIVATE waymark_core waymark_cli_lib waymark_test_support
  benchmark::benchmark
  benchmark::benchmark_main waymark_warnings)

# The markers benchmark compares our detector with zxing-cpp (Debian's libzxing-dev); only the
# benchmark links it, never waymark_core. libdmtx is the top-level pkg-config target.
find_package(ZXing REQUIRED)
target_link_libraries(waymark-bench PRIVATE ZXing::ZXing PkgConfig::DMTX)
