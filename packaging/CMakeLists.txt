# Installing PiezoDesk like a desktop program, and its Debian package.
#
#   cmake --install build [--prefix DIR]      bin/, share/applications, share/icons/hicolor
#   cmake --build build --target package      build/piezodesk_<version>_<arch>.deb (CPack DEB)
#
# The translations need nothing here: qt_add_translations (ui/CMakeLists.txt) compiles
# the .ts files into .qm files that are embedded in the executable as resources (:/i18n).
#
# Qwt: Debian 12 has no Qwt for Qt 6, so the one scripts/bootstrap built
# (/usr/local/qwt-6.3.0) is installed beside the executables, in lib/piezodesk/, and
# piezodesk finds it through the RPATH $ORIGIN/../lib/piezodesk. The installed tree (and
# the .deb) then needs only Debian's Qt 6 packages. A Qwt from the distribution (Ubuntu
# 24.04+, Fedora, Arch: in /usr/lib...) is not bundled; the package then depends on it.
include(GNUInstallDirs)

set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

set(piezo_programs piezoctl piezosim)
if(PIEZODESK_BUILD_UI)
    list(APPEND piezo_programs piezodesk)
endif()
install(TARGETS ${piezo_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# qt_standard_project_setup() gives every executable the install RPATH $ORIGIN:$ORIGIN/../lib;
# they need none (Qt is the system's), only piezodesk gets the one to the bundled Qwt below.
set_target_properties(${piezo_programs} PROPERTIES INSTALL_RPATH "")

if(PIEZODESK_BUILD_UI)
    file(REAL_PATH "${Qwt_LIBRARY}" piezo_qwt_file)
    set(piezo_bundle_qwt_default ON)
    if(piezo_qwt_file MATCHES "^(/usr)?/lib(32|64)?/")
        set(piezo_bundle_qwt_default OFF)
    endif()
    option(PIEZODESK_BUNDLE_QWT
           "Install the Qwt library beside the executables (lib/piezodesk, found through an $ORIGIN-relative RPATH)"
           ${piezo_bundle_qwt_default})

    if(PIEZODESK_BUNDLE_QWT)
        # Installed under its SONAME (libqwt.so.6.3, read by cmake/FindQwt.cmake), the only
        # name the loader asks for; the file's own name where objdump was missing.
        get_filename_component(piezo_qwt_soname "${piezo_qwt_file}" NAME)
        if(Qwt_SONAME)
            set(piezo_qwt_soname "${Qwt_SONAME}")
        endif()
        set(piezo_private_libdir "${CMAKE_INSTALL_LIBDIR}/piezodesk")
        install(FILES "${piezo_qwt_file}" DESTINATION ${piezo_private_libdir}
                RENAME "${piezo_qwt_soname}"
                PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
        file(RELATIVE_PATH piezo_bin_to_private "${CMAKE_INSTALL_FULL_BINDIR}"
             "${CMAKE_INSTALL_FULL_LIBDIR}/piezodesk")
        # The build tree keeps its RPATH to the bootstrap's Qwt; the installed piezodesk
        # gets only the relative one (no /usr/local/qwt path travels with it).
        set_target_properties(piezodesk PROPERTIES
            INSTALL_RPATH "$ORIGIN/${piezo_bin_to_private}")
        message(STATUS "Install: bundling ${piezo_qwt_file} as "
                       "${piezo_private_libdir}/${piezo_qwt_soname}")
    endif()

    install(FILES piezodesk.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES ${PROJECT_SOURCE_DIR}/resources/piezodesk.svg
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    # rendered from piezodesk.svg: rsvg-convert -w 256 -h 256 piezodesk.svg -o piezodesk-256.png
    install(FILES ${PROJECT_SOURCE_DIR}/resources/piezodesk-256.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps
            RENAME piezodesk.png)
endif()

# CPack: the Debian package.
set(PIEZODESK_PACKAGE_MAINTAINER
    "PiezoDesk maintainers <maintainers@users.noreply.piezodesk.example>"
    CACHE STRING "Maintainer field of the Debian package")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME piezodesk)
set(CPACK_PACKAGE_VENDOR "PiezoDesk")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${PIEZODESK_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "operator application for nanoscale piezoelectric ceramic actuators")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_PACKAGE_NAME piezodesk)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${PIEZODESK_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Debian's extended description (CPack puts the summary line above it and indents it).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "PiezoDesk drives the piezo stacks of a nanomanipulator inside a scanning
electron microscope through their PC/104 controller (0-150 V, strain-gauge
displacement) over Ethernet or a serial line: zero position, steady-state
sweep and hysteresis, step test, transfer-function identification, PID
tuning and closed-loop verification, with a session database and reports.
.
The package holds the Qt 6 window (piezodesk), the command line (piezoctl)
and a virtual PC/104 controller (piezosim), so that everything works without
hardware.")
# dpkg-shlibdeps names the packages of every library the executables and the bundled
# Qwt link (libc6, libstdc++6, libqt6core6 ... libqt6svg6, with versions); the ones it
# cannot see are the Qt plugins loaded at run time: the SQLite driver of the session
# store (the platform plugins are in libqt6gui6, the SVG icon engine in libqt6svg6).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite")
# Qt's own strings in the window's language (de, zh_CN); the window works without them.
# A font with Chinese glyphs for the zh_CN translation (either will do).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, fonts-noto-cjk | fonts-wqy-microhei")

set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/" "/out/")

include(CPack)
