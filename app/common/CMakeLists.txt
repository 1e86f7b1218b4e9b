# What the three programs share about being a Unix process: signals turned into Qt signals,
# children that end with their parent, and the version they print. Qt Core only.
set(_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/waymark_version.hpp)
# Always run, rewrites the header only when the commit changed (cmake/git_version.cmake).
add_custom_target(waymark_git_version
  BYPRODUCTS ${_version_header}
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_version_header}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  COMMENT "Project version and git commit"
  VERBATIM)

add_library(waymark_app_common STATIC
  unix_signals.hpp unix_signals.cpp
  child_process.hpp child_process.cpp
  version_text.hpp version_text.cpp
  secret_file.hpp secret_file.cpp
)
add_dependencies(waymark_app_common waymark_git_version)
target_include_directories(waymark_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(waymark_app_common PUBLIC Qt6::Core PRIVATE waymark_warnings)
