# packaging — what `cmake --install` puts beside the executables, and the CPack packages
# (DEB and TGZ) made of it. The executables install themselves (app/CMakeLists.txt); the
# translations are compiled by translations/CMakeLists.txt (UG_QM_FILES).
#
# Layout (prefix /usr in the DEB, the package's own folder in the TGZ):
#   bin/underglass, bin/underglass-cli
#   share/underglass/{ocio,pigments,demo,translations}   found by the executables relative to
#                                                        themselves (../share/underglass)
#   share/applications, share/metainfo, share/mime/packages, share/icons/hicolor, share/man/man1
#   share/doc/underglass/{copyright,changelog.gz}

set(UG_DATADIR ${CMAKE_INSTALL_DATADIR}/underglass)
set(UG_APP_ID org.underglass.Underglass)
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# --- data the executables read --------------------------------------------------------------
# The OCIO config and the Curtis palette are compiled into ug::core as Qt resources; the files
# are installed too, for pipeline tools (ociocheck, a farm's colour setup) to read.
install(FILES ${PROJECT_SOURCE_DIR}/resources/ocio/config.ocio DESTINATION ${UG_DATADIR}/ocio)
install(FILES ${PROJECT_SOURCE_DIR}/resources/pigments/curtis.json DESTINATION ${UG_DATADIR}/pigments)
install(FILES ${PROJECT_SOURCE_DIR}/resources/demo/demo.ugsession DESTINATION ${UG_DATADIR}/demo)
if(UG_QM_FILES)
    install(FILES ${UG_QM_FILES} DESTINATION ${UG_DATADIR}/translations)
endif()

# --- desktop integration --------------------------------------------------------------------
set(UG_PKG_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(${UG_APP_ID}.metainfo.xml ${UG_PKG_OUT}/${UG_APP_ID}.metainfo.xml @ONLY)
install(FILES ${UG_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${UG_PKG_OUT}/${UG_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES underglass-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME underglass.xml)
foreach(size 16 22 24 32 48 64 128 256 512)
    install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/hicolor/${size}x${size}/apps/${UG_APP_ID}.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/${UG_APP_ID}.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# --- manual pages and Debian documentation, compressed as Debian wants (gzip -9n) -------------
find_program(UG_GZIP gzip REQUIRED)
set(UG_GZ_FILES)
foreach(page underglass.1 underglass-cli.1 changelog)
    configure_file(${page} ${UG_PKG_OUT}/${page} @ONLY)
    add_custom_command(OUTPUT ${UG_PKG_OUT}/${page}.gz
        COMMAND ${UG_GZIP} -9nf -k ${UG_PKG_OUT}/${page}
        DEPENDS ${UG_PKG_OUT}/${page}
        COMMENT "Compressing ${page}")
    list(APPEND UG_GZ_FILES ${UG_PKG_OUT}/${page}.gz)
endforeach()
add_custom_target(ug_packaging_docs ALL DEPENDS ${UG_GZ_FILES})
install(FILES ${UG_PKG_OUT}/underglass.1.gz ${UG_PKG_OUT}/underglass-cli.1.gz
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES copyright ${UG_PKG_OUT}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/underglass)

# --- CPack ------------------------------------------------------------------------------------
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGE_NAME underglass)
set(CPACK_PACKAGE_VENDOR "Underglass")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Underglass maintainers <maintainers@underglass.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "paint-on-glass animation with physically simulated media")
# Lines of at most 80 characters (lintian); an empty line becomes " ." in the control file.
set(CPACK_PACKAGE_DESCRIPTION
    "Underglass is a production suite for paint-on-glass animation. Animators
paint with simulated watercolour, gouache, impasto, pastel and pencil, and
make every next frame by pushing the wet paint of the current one with
fingers, brushes, palette knives or tissue, on a multitouch camera table, a
tablet or a mouse. It adds layers, masks, onion skin, flipbook, keyframes,
undo, drying-time control, a paint library and colour-managed
image-sequence export.

This package holds the application (underglass) and the batch tool for
render farms (underglass-cli), with Dutch and French translations.")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_CHECKSUM SHA256)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so dpkg-shlibdeps cannot see them: the X11/Wayland platform plugins
# for the window, Mesa for the OpenGL canvas, Qt's own strings in the user's language.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_SOURCE_GENERATOR "")
include(CPack)
