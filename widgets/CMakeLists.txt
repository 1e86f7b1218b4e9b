# waymark_code_sheet: printable DataMatrix code sheets drawn with QPainter (Qt Gui only, no
# widgets), shared by waymark-cli (PDF) and the studio (printer).
add_library(waymark_code_sheet STATIC code_sheet.hpp code_sheet.cpp)
target_include_directories(waymark_code_sheet PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_code_sheet PUBLIC waymark_core Qt6::Gui PRIVATE waymark_warnings)

if(NOT WAYMARK_BUILD_STUDIO)
  return()
endif()

# waymark_widgets: Qt views over core data (map views and their scene items, the local view,
# the telemetry plot, table models). No sockets, no files.
add_library(waymark_widgets STATIC
  map_view.hpp map_view.cpp
  trajectory_item.hpp trajectory_item.cpp
  map_items.hpp map_items.cpp
  lights_layer_item.hpp lights_layer_item.cpp
  exposed_area.hpp
  map_scenes.hpp map_scenes.cpp
  marker_map_scene.hpp marker_map_scene.cpp
  coverage_scene.hpp coverage_scene.cpp
  local_view_widget.hpp local_view_widget.cpp
  telemetry_plot.hpp telemetry_plot.cpp
  route_models.hpp route_models.cpp
  topo_map_items.hpp topo_map_items.cpp
  topo_map_view.hpp topo_map_view.cpp
  topo_belief_bars.hpp topo_belief_bars.cpp
)
target_include_directories(waymark_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_widgets
  PUBLIC waymark_core waymark_code_sheet Qt6::Widgets
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 waymark_warnings)
