# FindQwt: the Qt 6 build of Qwt (>= 6.2), as the imported target Qwt::Qwt.
#
# Looks in a distribution package (libqwt-qt6-dev on Ubuntu 24.04+ and Debian sid,
# qwt-qt6 on Fedora, qwt on Arch) and in the prefix scripts/bootstrap installs to
# (/usr/local/qwt-6.3.0). Qwt's own pkg-config file for Qt 6 is broken (it requires
# Qt5Widgets), so it is not used. Set Qwt_ROOT to point at another prefix.
#
# Checks that the library found is the Qt 6 build: a Qt 5 Qwt must never be linked.

set(_qwt_hints ${Qwt_ROOT} $ENV{Qwt_ROOT} /usr/local/qwt-6.3.0 /usr/local/qwt-6.2.0)
file(GLOB _qwt_local_prefixes LIST_DIRECTORIES true /usr/local/qwt-6.*)
list(APPEND _qwt_hints ${_qwt_local_prefixes})

find_path(Qwt_INCLUDE_DIR
    NAMES qwt_global.h
    HINTS ${_qwt_hints}
    PATH_SUFFIXES include include/qwt-qt6 include/qt6/qwt include/qwt6-qt6 include/qwt
    NO_DEFAULT_PATH)
find_path(Qwt_INCLUDE_DIR NAMES qwt_global.h PATH_SUFFIXES qwt-qt6 qt6/qwt qwt6-qt6)

find_library(Qwt_LIBRARY
    NAMES qwt-qt6 qwt
    HINTS ${_qwt_hints}
    PATH_SUFFIXES lib lib64
    NO_DEFAULT_PATH)
find_library(Qwt_LIBRARY NAMES qwt-qt6)

set(_qwt_fail_hint "Run scripts/bootstrap (as root) to build Qwt 6.3 for Qt 6 from Debian's source package.")

if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
    file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line
         REGEX "^#define[ \t]+QWT_VERSION_STR[ \t]+\"[0-9.]+\"")
    string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_version_line}")
endif()

# The Qt a Qwt library was built with shows in the Qt libraries it depends on; the same
# listing gives its SONAME (Qwt_SONAME: the name packaging/ installs a bundled Qwt under).
if(Qwt_LIBRARY AND (NOT Qwt_QT_MAJOR_CHECKED STREQUAL "${Qwt_LIBRARY}"
                   OR NOT DEFINED CACHE{Qwt_SONAME}))
    find_program(_qwt_objdump NAMES objdump)
    if(_qwt_objdump)
        execute_process(COMMAND ${_qwt_objdump} -p "${Qwt_LIBRARY}"
                        OUTPUT_VARIABLE _qwt_deps ERROR_QUIET)
        if(_qwt_deps MATCHES "libQt5")
            message(FATAL_ERROR "Qwt at ${Qwt_LIBRARY} is built for Qt 5; PiezoDesk needs the Qt 6 build. ${_qwt_fail_hint}")
        endif()
        if(NOT _qwt_deps MATCHES "libQt6")
            message(FATAL_ERROR "Qwt at ${Qwt_LIBRARY} does not link Qt 6. ${_qwt_fail_hint}")
        endif()
        set(_qwt_soname "")
        if(_qwt_deps MATCHES "SONAME[ \t]+([^ \t\r\n]+)")
            set(_qwt_soname "${CMAKE_MATCH_1}")
        endif()
        set(Qwt_SONAME "${_qwt_soname}" CACHE INTERNAL "")
    endif()
    set(Qwt_QT_MAJOR_CHECKED "${Qwt_LIBRARY}" CACHE INTERNAL "")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt
    REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
    VERSION_VAR Qwt_VERSION
    REASON_FAILURE_MESSAGE "${_qwt_fail_hint}")

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
    add_library(Qwt::Qwt SHARED IMPORTED)
    set_target_properties(Qwt::Qwt PROPERTIES
        IMPORTED_LOCATION "${Qwt_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
        INTERFACE_COMPILE_DEFINITIONS QWT_DLL)
    target_link_libraries(Qwt::Qwt INTERFACE
        Qt6::Widgets Qt6::PrintSupport Qt6::Svg Qt6::Concurrent)
endif()
mark_as_advanced(Qwt_INCLUDE_DIR Qwt_LIBRARY)
