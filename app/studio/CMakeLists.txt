# waymark: the operator studio, a thin main over waymark_studio_lib (document, undo commands,
# robot link, demo session, main window).
add_library(waymark_studio_lib STATIC
  project_file.hpp project_file.cpp
  project_document.hpp project_document.cpp
  undo_commands.hpp undo_commands.cpp
  demo_session.hpp demo_session.cpp
  robot_console.hpp robot_console.cpp robots_dock.hpp robots_dock.cpp studio_metatypes.hpp wheel_guard.hpp wheel_guard.cpp
  live_learning.hpp live_learning.cpp
  help_texts.hpp help_texts.cpp
  view_linker.hpp view_linker.cpp
  main_window.hpp main_window.cpp document_views.hpp document_views.cpp recent_files.hpp recent_files.cpp robot_status_bar.hpp
  robot_status_bar.cpp telemetry_views.hpp telemetry_views.cpp
  robot_map_dock.hpp robot_map_dock.cpp
  route_dock.hpp route_dock.cpp
  state_names.hpp state_names.cpp
  print_codes_dialog.hpp print_codes_dialog.cpp
  code_placement_window.hpp code_placement_window.cpp
  marker_map_dock.hpp marker_map_dock.cpp
  topo_map_dock.hpp topo_map_dock.cpp
  studio_app.hpp studio_app.cpp
)
target_include_directories(waymark_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_studio_lib
  PUBLIC waymark_widgets waymark_core waymark_app_common waymark_robot_link Qt6::Widgets Qt6::Network Qt6::PrintSupport
  PRIVATE waymark_warnings)
# Bundled worlds and scenarios: the source tree while developing, <prefix>/share/waymark when
# installed (DemoSession::resourceDir).
target_compile_definitions(waymark_studio_lib PRIVATE
  WAYMARK_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  WAYMARK_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/waymark")

add_executable(waymark main.cpp)
target_link_libraries(waymark PRIVATE waymark_studio_lib waymark_warnings)
# The window icon (the installed theme icon is preferred; this one serves the build tree).
qt_add_resources(waymark studio_icon PREFIX /icons BASE ${PROJECT_SOURCE_DIR}/packaging/icons
  FILES ${PROJECT_SOURCE_DIR}/packaging/icons/io.waymark.Studio-256.png
        ${PROJECT_SOURCE_DIR}/packaging/icons/io.waymark.Studio-48.png)

get_target_property(_studio_sources waymark_studio_lib SOURCES)
get_target_property(_widget_sources waymark_widgets SOURCES)
set(_lupdate_sources)
foreach(s IN LISTS _studio_sources)
  list(APPEND _lupdate_sources ${CMAKE_CURRENT_SOURCE_DIR}/${s})
endforeach()
list(APPEND _lupdate_sources ${PROJECT_SOURCE_DIR}/app/link/robot_link.cpp)
get_target_property(_code_sheet_sources waymark_code_sheet SOURCES)
foreach(s IN LISTS _widget_sources _code_sheet_sources)
  list(APPEND _lupdate_sources ${PROJECT_SOURCE_DIR}/widgets/${s})
endforeach()
# Translations: waymark_LANG.qm next to the program in the build tree, installed under
# <prefix>/share/waymark/translations (studio_app.cpp looks in both).
# `cmake --build . --target update_translations` runs lupdate over the studio and widget sources.
qt_add_translations(waymark
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/waymark_fr.ts
           ${PROJECT_SOURCE_DIR}/translations/waymark_ja.ts
  SOURCES ${_lupdate_sources}
  QM_FILES_OUTPUT_VARIABLE _qm_files)

install(TARGETS waymark RUNTIME DESTINATION bin COMPONENT studio)
install(FILES ${_qm_files} DESTINATION share/waymark/translations COMPONENT studio)
