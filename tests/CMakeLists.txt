find_package(GTest REQUIRED)
find_package(benchmark QUIET)
include(GoogleTest)

# Every test runs offscreen and with its own HOME and XDG dirs, so no test ever
# touches the user's settings or data.
set(PIEZO_TEST_ENV
    QT_QPA_PLATFORM=offscreen
    HOME=${CMAKE_CURRENT_BINARY_DIR}/home
    XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/.config
    XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/.local/share
    XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/.cache
    XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/home/run)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/home/run)

# piezo_add_test(name [GUI|EVENTLOOP] SOURCES a.cpp b.cpp [LIBS x y])
# Links LIBS (default: piezocore). Plain suites use gtest_main; EVENTLOOP suites get a
# QCoreApplication (tests/support/core_test_main.cpp); GUI suites a QApplication on
# the offscreen platform (tests/gui/gui_test_main.cpp).
function(piezo_add_test name)
    cmake_parse_arguments(T "GUI;EVENTLOOP" "" "SOURCES;LIBS" ${ARGN})
    if(NOT T_LIBS)
        set(T_LIBS piezocore)
    endif()
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} piezo_warnings GTest::gtest)
    if(T_GUI)
        target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/gui/gui_test_main.cpp)
        target_link_libraries(${name} PRIVATE piezoui)
    elseif(T_EVENTLOOP)
        target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/core_test_main.cpp)
    else()
        target_link_libraries(${name} PRIVATE GTest::gtest_main)
    endif()
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE
        PIEZO_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
        PIEZO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name}
        PROPERTIES ENVIRONMENT "${PIEZO_TEST_ENV}"
        DISCOVERY_TIMEOUT 30)
endfunction()

# piezo_add_benchmark(name SOURCES ...): built, never run as a test.
function(piezo_add_benchmark name)
    cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
    if(NOT benchmark_FOUND)
        return()
    endif()
    add_executable(${name} ${B_SOURCES})
    if(NOT B_LIBS)
        set(B_LIBS piezocore)
    endif()
    target_link_libraries(${name} PRIVATE ${B_LIBS} piezo_warnings benchmark::benchmark)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endfunction()

add_subdirectory(protocol)
add_subdirectory(firmware)
add_subdirectory(link)
add_subdirectory(data)
add_subdirectory(ident)
add_subdirectory(control)
add_subdirectory(store)
add_subdirectory(integration)
add_subdirectory(experiment)
add_subdirectory(session)
if(PIEZODESK_BUILD_UI)
    add_subdirectory(gui)
    add_subdirectory(packaging)
endif()
add_subdirectory(bench)
add_subdirectory(fuzz)
