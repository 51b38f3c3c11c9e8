cmake_minimum_required(VERSION 3.22)
project(PiezoDesk VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Operator application for nanoscale piezoelectric ceramic actuators")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PIEZODESK_BUILD_UI "Build the Qt Widgets GUI (needs Qwt for Qt 6)" ON)
option(PIEZODESK_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(piezo_qt_components Core Network SerialPort Sql)
if(PIEZODESK_BUILD_UI)
    # Test: piezodesk's self-test presses keys and clicks through the window with QTest.
    list(APPEND piezo_qt_components Widgets PrintSupport Svg Concurrent LinguistTools Test)
endif()
if(PIEZODESK_BUILD_TESTS)
    list(APPEND piezo_qt_components Test)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${piezo_qt_components})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(PIEZODESK_BUILD_UI)
    find_package(Qwt 6.2 REQUIRED)
endif()

qt_standard_project_setup()

# Warnings for the project's own targets only (not for Qwt, Eigen or GoogleTest).
add_library(piezo_warnings INTERFACE)
target_compile_options(piezo_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

add_subdirectory(core)
if(PIEZODESK_BUILD_UI)
    add_subdirectory(ui)
endif()
add_subdirectory(app)
# cmake --install and the Debian package (CPack); see docs/packaging.md.
add_subdirectory(packaging)

if(PIEZODESK_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
