cmake_minimum_required(VERSION 3.24)
project(waymark VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WAYMARK_BUILD_TESTS "Build the tests" ON)
option(WAYMARK_BUILD_BENCH "Build waymark-bench" ON)
option(WAYMARK_BUILD_STUDIO "Build the studio (waymark) and its widgets" ON)
option(WAYMARK_BUILD_VDA5050 "Build waymark-vda5050, the VDA 5050 bridge (libmosquitto)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Warnings are set per target through this interface library, never globally.
add_library(waymark_warnings INTERFACE)
target_compile_options(waymark_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>) # clang (preset fuzz) has no -Wshadow=local

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DMTX REQUIRED IMPORTED_TARGET libdmtx)

find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets Network Test PrintSupport LinguistTools)
find_package(QCustomPlotQt6 REQUIRED)
qt_standard_project_setup()

add_subdirectory(core)
# Before app/cli: waymark-cli prints code sheets with the widgets' renderer (Qt Gui only).
add_subdirectory(widgets)
add_subdirectory(app/common)
add_subdirectory(app/link)
add_subdirectory(app/cli)
add_subdirectory(app/robotd)
if(WAYMARK_BUILD_VDA5050)
  add_subdirectory(app/vda5050) # waymark-vda5050, the fleet bridge (libmosquitto)
endif()
if(WAYMARK_BUILD_STUDIO)
  add_subdirectory(app/studio)
  add_subdirectory(tools/screenshots) # the user guide's screenshots (waymark-screenshots)
endif()

add_subdirectory(packaging) # install rules, man pages and the Debian packages (CPack)

if(WAYMARK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
