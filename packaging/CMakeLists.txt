# packaging/: install rules for `cmake --install` and the Debian package
# built by CPack (`cpack -G DEB` in the build tree; scripts/package-check.sh
# builds, lints and, as root, installs and removes it).
include(GNUInstallDirs)

set(HC_DOC_DIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/hydrocast)
set(HC_DATA_DIR ${CMAKE_INSTALL_DATAROOTDIR}/hydrocast)

# `install` builds only what it installs (the install step below names its
# files); a full `all` build of tests and benchmarks is not needed for a package.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON PARENT_SCOPE)

set(HC_PACKAGED_TARGETS)
foreach(t hydrocast hydrocast-cli hydrocast-rig)
  if(TARGET ${t})
    list(APPEND HC_PACKAGED_TARGETS ${t})
  endif()
endforeach()
if(HC_PACKAGED_TARGETS)
  install(TARGETS ${HC_PACKAGED_TARGETS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# the icon: the SVG as hicolor scalable, and a 256 px PNG rendered from it
set(HC_PACKAGE_FILES)
if(TARGET Qt6::Svg AND TARGET Qt6::Gui)
  add_executable(hc-render-icon render_icon.cpp)
  target_link_libraries(hc-render-icon PRIVATE Qt6::Gui Qt6::Svg)
  set_target_properties(hc-render-icon PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  hc_target_defaults(hc-render-icon)
  set(HC_ICON_PNG ${CMAKE_CURRENT_BINARY_DIR}/icons/256x256/hydrocast.png)
  add_custom_command(OUTPUT ${HC_ICON_PNG}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/256x256
    COMMAND hc-render-icon ${PROJECT_SOURCE_DIR}/resources/icons/hydrocast.svg ${HC_ICON_PNG} 256
    DEPENDS hc-render-icon ${PROJECT_SOURCE_DIR}/resources/icons/hydrocast.svg
    COMMENT "Rendering the 256 px icon")
  list(APPEND HC_PACKAGE_FILES ${HC_ICON_PNG})
  install(FILES ${HC_ICON_PNG} DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/256x256/apps)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/hydrocast.svg
  DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/hydrocast.desktop
  DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/applications)

# rig and protocol files
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/rigs ${PROJECT_SOURCE_DIR}/resources/protocols
  ${PROJECT_SOURCE_DIR}/resources/text-profiles
  DESTINATION ${HC_DATA_DIR} FILES_MATCHING PATTERN "*.json")

# documentation, copyright, the changelog (gzip -9n: no time stamp, as Debian wants)
file(GLOB HC_DOCS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${HC_DOCS} DESTINATION ${HC_DOC_DIR})
install(FILES copyright DESTINATION ${HC_DOC_DIR})
find_program(HC_GZIP gzip REQUIRED)
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
set(HC_CHANGELOG_GZ ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${HC_CHANGELOG_GZ}
  COMMAND ${HC_GZIP} -9nc ${CMAKE_CURRENT_BINARY_DIR}/changelog > ${HC_CHANGELOG_GZ}
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog VERBATIM)
list(APPEND HC_PACKAGE_FILES ${HC_CHANGELOG_GZ})
install(FILES ${HC_CHANGELOG_GZ} DESTINATION ${HC_DOC_DIR})

# manual pages
foreach(m hydrocast hydrocast-cli hydrocast-rig)
  configure_file(man/${m}.1 ${CMAKE_CURRENT_BINARY_DIR}/man/${m}.1 @ONLY)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/man/${m}.1.gz
    COMMAND ${HC_GZIP} -9nc ${CMAKE_CURRENT_BINARY_DIR}/man/${m}.1 > ${CMAKE_CURRENT_BINARY_DIR}/man/${m}.1.gz
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/man/${m}.1 VERBATIM)
  list(APPEND HC_PACKAGE_FILES ${CMAKE_CURRENT_BINARY_DIR}/man/${m}.1.gz)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/${m}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()

# everything the install step needs: `cmake --build B --target hc_package_inputs`
add_custom_target(hc_package_files ALL DEPENDS ${HC_PACKAGE_FILES})
add_custom_target(hc_package_inputs)
add_dependencies(hc_package_inputs hc_package_files ${HC_PACKAGED_TARGETS})

# the Debian package
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hydrocast)
set(CPACK_PACKAGE_VENDOR "HydroCast")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "HydroCast maintainers <hydrocast@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "hydraulic cylinder displacement prediction for test rigs")
# CPack puts the summary first and indents these lines itself; an empty
# line becomes the paragraph separator " ."
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "HydroCast predicts where a hydraulic cylinder's piston will be 100 ms from
now, from the five sensors a test rig reads (cap- and rod-side pressure,
inlet flow, oil temperature, displacement), with a cascade of small neural
networks trained on strokes recorded over a test matrix.

The package holds the desktop application (live view, experiment wizard,
safety monitor, event log), the command line tool for simulation,
training, evaluation and model export, and a digital twin of the test rig
that serves as a serial data acquisition device.")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "HydroCast maintainers <hydrocast@example.org>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://hydrocast.example.org")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# qtbase's own German and Chinese strings (dialog buttons), loaded when present
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
# plugins dpkg-shlibdeps cannot see: the xcb platform and the SVG icon engine
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libqt6svg6")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/package)
include(CPack)
