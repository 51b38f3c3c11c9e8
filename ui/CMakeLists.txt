# piezoui: the Qt Widgets + Qwt layer over piezocore.
add_library(piezoui STATIC
    live_plot.h live_plot.cpp
    main_window.h main_window.cpp
    i18n.h i18n.cpp)
target_include_directories(piezoui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(piezoui PUBLIC piezocore Qt6::Widgets Qwt::Qwt PRIVATE piezo_warnings)

# The application icon, and the German translation of the window (lupdate scans ui/ and
# app/piezodesk; `cmake --build build --target update_translations` refreshes the .ts).
qt_add_resources(piezoui "piezodesk_resources"
    PREFIX "/"
    BASE ${PROJECT_SOURCE_DIR}/resources
    FILES ${PROJECT_SOURCE_DIR}/resources/piezodesk.svg)
qt_add_translations(piezoui
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/piezodesk_de.ts
    SOURCES live_plot.cpp main_window.cpp ${PROJECT_SOURCE_DIR}/app/piezodesk/main.cpp
    RESOURCE_PREFIX "/i18n")
