# Install layout (GNUInstallDirs) and the Debian package (CPack DEB).
include(GNUInstallDirs)

set(MEX_DATA_DIR "${CMAKE_INSTALL_DATADIR}/motion-explorer")
# Scenes refer to robots as ../assets/..., so both go side by side.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenes" DESTINATION "${MEX_DATA_DIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/assets" DESTINATION "${MEX_DATA_DIR}"
        PATTERN "*.py" EXCLUDE)
install(FILES motion-explorer.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES io.github.motion_explorer.MotionExplorer.metainfo.xml DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
install(FILES icons/motion-explorer.svg DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
foreach(size 48 128 256)
  install(FILES icons/motion-explorer-${size}.png
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps"
          RENAME motion-explorer.png)
endforeach()
foreach(page motion-explorer motion-explorer-cli)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz"
    COMMAND gzip -9 -n -c "${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1" > "${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1")
  list(APPEND MEX_MAN_PAGES "${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz")
endforeach()
add_custom_target(man_pages ALL DEPENDS ${MEX_MAN_PAGES})
install(FILES ${MEX_MAN_PAGES} DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "motion-explorer")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "Motion Explorer team")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Explore the local minima of multi-robot motion planning problems")
set(CPACK_PACKAGE_DESCRIPTION
    "Finds local minima of the path space of multi-robot motion-planning problems over a
 fiber-bundle sequence of simplified levels (Orthey and Toussaint, WAFR 2020), shows them in a
 local-minima tree and animates them in a 3D view. Includes the headless motion-explorer-cli.")
set(CPACK_PACKAGE_CONTACT "Motion Explorer team <motion-explorer@users.noreply.github.com>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
include(CPack)
