# waymark-screenshots: the user guide's studio screenshots (docs/images), made by driving the
# studio's main window through the tsukuba demo. Built with the studio so that it keeps
# compiling; not a test.
add_executable(waymark-screenshots screenshots.cpp)
target_link_libraries(waymark-screenshots PRIVATE waymark_studio_lib waymark_core Qt6::Test
  waymark_warnings)
