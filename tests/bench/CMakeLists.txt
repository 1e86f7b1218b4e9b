# waymark-bench: Google Benchmark cases for per-frame work. Built by default (WAYMARK_BUILD_BENCH)
# so that it keeps compiling, but never registered with CTest: speed is not asserted in tests.
find_package(benchmark REQUIRED)

add_executable(waymark-bench light_detection_bench.cpp)
target_link_libraries(waymark-bench PRIVATE waymark_core benchmark::benchmark
  benchmark::benchmark_main waymark_warnings)
