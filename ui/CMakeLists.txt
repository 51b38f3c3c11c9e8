# piezoui: the Qt Widgets + Qwt layer over piezocore.
add_library(piezoui STATIC
    live_plot.h live_plot.cpp
    main_window.h main_window.cpp)
target_include_directories(piezoui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(piezoui PUBLIC piezocore Qt6::Widgets Qwt::Qwt PRIVATE piezo_warnings)
