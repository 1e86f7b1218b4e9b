# Debian packages (CPack DEB), split the way robot sites install Waymark:
#   waymark-studio  the studio, its translations, desktop entry, icon, metainfo, user guide
#   waymark-robot   waymarkd, its systemd unit, /etc/waymark/waymarkd.conf, the service user
#   waymark-tools   waymark-cli and the sample worlds and scenarios under /usr/share/waymark
# `cmake --build BUILD --target package` (or `cpack` in BUILD) writes them into BUILD;
# docs/packaging.md says what each holds and how they were checked.
find_package(Python3 COMPONENTS Interpreter REQUIRED)

# --- Man pages, made from each program's own --help (tools/manpages/make_manpage.py).
set(_man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
file(MAKE_DIRECTORY ${_man_dir})
set(_man_pages)
function(waymark_man_page name target component)
  set(out ${_man_dir}/${name}.1.gz)
  add_custom_command(OUTPUT ${out}
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/manpages/make_manpage.py
            --program $<TARGET_FILE:${target}> --name ${name} --out ${out} ${ARGN}
    DEPENDS ${target} ${PROJECT_SOURCE_DIR}/tools/manpages/make_manpage.py
    COMMENT "Man page ${name}(1) from ${name} --help"
    VERBATIM)
  install(FILES ${out} DESTINATION share/man/man1 COMPONENT ${component})
  set(_man_pages ${_man_pages} ${out} PARENT_SCOPE)
endfunction()
waymark_man_page(waymark-cli waymark-cli tools --subcommands --see-also waymark,waymarkd)
waymark_man_page(waymarkd waymarkd robot --see-also waymark,waymark-cli)
if(WAYMARK_BUILD_VDA5050)
  waymark_man_page(waymark-vda5050 waymark-vda5050 robot --see-also waymarkd,mosquitto)
endif()
if(WAYMARK_BUILD_STUDIO)
  waymark_man_page(waymark waymark studio --see-also waymarkd,waymark-cli)
endif()
add_custom_target(man_pages ALL DEPENDS ${_man_pages})

# --- waymark-tools: the samples, as the studio's demo and waymark-cli find them.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/worlds ${PROJECT_SOURCE_DIR}/resources/scenarios
        DESTINATION share/waymark COMPONENT tools)
install(FILES copyright DESTINATION share/doc/waymark-tools COMPONENT tools)

# --- waymark-robot: the service and its simulated robot (the tsukuba sample, its world beside
# it, so the package needs no other).
file(READ ${PROJECT_SOURCE_DIR}/resources/scenarios/tsukuba.scenario.json _sim_source)
string(REPLACE "\"../worlds/tsukuba.world.json\"" "\"tsukuba.world.json\"" _sim "${_sim_source}")
if(_sim STREQUAL _sim_source)
  message(FATAL_ERROR "packaging: tsukuba.scenario.json no longer names ../worlds/tsukuba.world.json; "
                      "update the robot package's copy")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sim.scenario.json "${_sim}")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sim.scenario.json
              ${PROJECT_SOURCE_DIR}/resources/worlds/tsukuba.world.json
        DESTINATION share/waymark/robot COMPONENT robot)
install(FILES robot/waymarkd.conf DESTINATION /etc/waymark COMPONENT robot)
install(FILES robot/waymarkd.service DESTINATION /lib/systemd/system COMPONENT robot)
install(FILES copyright ${PROJECT_SOURCE_DIR}/docs/protocol.md
              ${PROJECT_SOURCE_DIR}/docs/robot-service.md
        DESTINATION share/doc/waymark-robot COMPONENT robot)

# --- waymark-studio: desktop integration and the user guide.
if(WAYMARK_BUILD_STUDIO)
  install(FILES desktop/io.waymark.Studio.desktop DESTINATION share/applications
          COMPONENT studio)
  install(FILES desktop/io.waymark.Studio.metainfo.xml DESTINATION share/metainfo
          COMPONENT studio)
  install(FILES desktop/io.waymark.Studio.mime.xml DESTINATION share/mime/packages
          RENAME io.waymark.Studio.xml COMPONENT studio)
  install(FILES icons/io.waymark.Studio.svg DESTINATION share/icons/hicolor/scalable/apps
          COMPONENT studio)
  foreach(size IN ITEMS 16 32 48 64 128 256)
    install(FILES icons/io.waymark.Studio-${size}.png
            DESTINATION share/icons/hicolor/${size}x${size}/apps
            RENAME io.waymark.Studio.png COMPONENT studio)
  endforeach()
  install(FILES copyright ${PROJECT_SOURCE_DIR}/docs/user-guide.md
          DESTINATION share/doc/waymark-studio COMPONENT studio)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION share/doc/waymark-studio
          COMPONENT studio)
endif()

# --- CPack: one .deb per component, dependencies from dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME waymark)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The Waymark developers")
set(CPACK_PACKAGE_CONTACT "The Waymark developers <waymark@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL tools robot)
if(WAYMARK_BUILD_STUDIO)
  list(APPEND CPACK_COMPONENTS_ALL studio)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON) # the symbols stay in the build tree
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE https://waymark.example.org/)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)

set(CPACK_DEBIAN_STUDIO_PACKAGE_NAME waymark-studio)
set(CPACK_DEBIAN_STUDIO_PACKAGE_SECTION x11)
set(CPACK_COMPONENT_STUDIO_DESCRIPTION
  "Waymark studio: teach indoor robots their routes\nThe operator's desktop application: the robot's distorted map beside the corrected\nuser map, routes clicked in a local view, converted with jumps and sent as missions,\nthe robot followed live. Its --demo needs waymarkd (waymark-robot) and the samples\n(waymark-tools).")
# A window needs a platform plugin (xcb, wayland): not a library dpkg-shlibdeps can see.
set(CPACK_DEBIAN_STUDIO_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_STUDIO_PACKAGE_RECOMMENDS "waymark-tools, qt6-translations-l10n")
set(CPACK_DEBIAN_STUDIO_PACKAGE_SUGGESTS "waymark-robot")

set(CPACK_DEBIAN_ROBOT_PACKAGE_NAME waymark-robot)
set(CPACK_DEBIAN_ROBOT_PACKAGE_SECTION misc)
set(CPACK_COMPONENT_ROBOT_DESCRIPTION
  "Waymark robot core: the waymarkd service\nLearns landmark maps, accepts missions over TCP and navigates them. Runs as the\nunprivileged waymark user under systemd, configured in /etc/waymark/waymarkd.conf, and\nkeeps its map and missions in /var/lib/waymark across restarts.")
set(CPACK_DEBIAN_ROBOT_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_ROBOT_PACKAGE_CONTROL_EXTRA
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/postinst ${CMAKE_CURRENT_SOURCE_DIR}/robot/prerm
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/postrm ${CMAKE_CURRENT_SOURCE_DIR}/robot/conffiles)
set(CPACK_DEBIAN_ROBOT_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME waymark-tools)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION science)
set(CPACK_COMPONENT_TOOLS_DESCRIPTION
  "Waymark toolbox: waymark-cli and sample buildings\nEvery Waymark pipeline step headless (learn, correct, route convert, markers detect,\nsheet and plan, calibrate) and simulation scenarios measured against ground truth,\nwith sample worlds and scenarios under /usr/share/waymark.")
include(CPack)
