# What the three programs share about being a Unix process: signals turned into Qt signals, and
# children that end with their parent. Qt Core only.
add_library(waymark_app_common STATIC
  unix_signals.hpp unix_signals.cpp
  child_process.hpp child_process.cpp
)
target_include_directories(waymark_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_app_common PUBLIC Qt6::Core PRIVATE waymark_warnings)
