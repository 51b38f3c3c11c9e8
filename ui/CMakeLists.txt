# piezoui: the Qt Widgets + Qwt layer over piezocore: widgets, item models and wiring only
# (no SCPI, no SQL, no procedure logic - those are core's, reached through
# session::AppSession and the experiment catalog).
set(piezoui_sources
    main_window.h main_window.cpp
    settings.h settings.cpp
    report.h report.cpp
    i18n.h i18n.cpp
    pages/experiment_page.h pages/experiment_page.cpp
    pages/result_view.h pages/result_view.cpp
    pages/session_page.h pages/session_page.cpp
    pages/identification_page.h pages/identification_page.cpp
    pages/identification/record_source.h pages/identification/record_source.cpp
    pages/identification/structure_box.h pages/identification/structure_box.cpp
    pages/identification/model_table_pane.h pages/identification/model_table_pane.cpp
    pages/identification/model_plots.h pages/identification/model_plots.cpp
    pages/tuning_page.h pages/tuning_page.cpp
    pages/tuning/prediction_plots.h pages/tuning/prediction_plots.cpp
    pages/tuning/metrics_table.h pages/tuning/metrics_table.cpp
    pages/tuning/trials_view.h pages/tuning/trials_view.cpp
    pages/tuning/gain_editor.h pages/tuning/gain_editor.cpp
    pages/tuning/tune_presets.h pages/tuning/tune_presets.cpp
    pages/tuning/model_box.h pages/tuning/model_box.cpp
    pages/tuning/reference_path_box.h pages/tuning/reference_path_box.cpp
    pages/tuning/device_bar.h pages/tuning/device_bar.cpp
    pages/position_page.h pages/position_page.cpp
    models/runs_model.h models/runs_model.cpp
    models/model_table_model.h models/model_table_model.cpp
    plots/figure_plot.h plots/figure_plot.cpp
    plots/live_view.h plots/live_view.cpp
    plots/plot_tools.h plots/plot_tools.cpp
    plots/trace_item.h plots/trace_item.cpp
    plots/top_view.h plots/top_view.cpp
    widgets/channel_overview.h widgets/channel_overview.cpp
    widgets/axis_bar.h widgets/axis_bar.cpp
    widgets/manipulator_panel.h widgets/manipulator_panel.cpp
    widgets/parameter_form.h widgets/parameter_form.cpp
    widgets/log_slider.h widgets/log_slider.cpp
    widgets/page_parts.h widgets/page_parts.cpp
    widgets/online_model_panel.h widgets/online_model_panel.cpp
    widgets/output_panel.h widgets/output_panel.cpp
    widgets/rich_text_delegate.h widgets/rich_text_delegate.cpp)
add_library(piezoui STATIC ${piezoui_sources})
target_include_directories(piezoui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(piezoui PUBLIC piezocore Qt6::Widgets Qt6::PrintSupport Qwt::Qwt
                      PRIVATE piezo_warnings)

# The application icon, and the translations (German, Simplified Chinese): lupdate scans
# ui/, app/piezodesk and the user-visible messages of core/;
# `cmake --build build --target update_translations` refreshes the .ts files (a new string
# shows up there as unfinished, which tests/gui/test_translations refuses), lrelease
# compiles them into .qm files embedded under :/i18n (ui/i18n.cpp loads them).
qt_add_resources(piezoui "piezodesk_resources"
    PREFIX "/"
    BASE ${PROJECT_SOURCE_DIR}/resources
    FILES ${PROJECT_SOURCE_DIR}/resources/piezodesk.svg)
file(GLOB_RECURSE piezo_core_message_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/core/experiment/*.cpp ${PROJECT_SOURCE_DIR}/core/session/*.cpp
    ${PROJECT_SOURCE_DIR}/core/device/*.cpp ${PROJECT_SOURCE_DIR}/core/link/*.cpp)
# The recommendation's reason and the tuning notes, shown as they are in the window.
list(APPEND piezo_core_message_sources ${PROJECT_SOURCE_DIR}/core/ident/model_table.cpp
    ${PROJECT_SOURCE_DIR}/core/control/tuning.cpp ${PROJECT_SOURCE_DIR}/core/control/closed_loop.cpp)
set(piezo_ts_files
    ${PROJECT_SOURCE_DIR}/translations/piezodesk_de.ts
    ${PROJECT_SOURCE_DIR}/translations/piezodesk_zh_CN.ts)
# -no-obsolete: a string that left the sources leaves the .ts files too.
qt_add_translations(piezoui
    TS_FILES ${piezo_ts_files}
    SOURCES ${piezoui_sources} ${PROJECT_SOURCE_DIR}/app/piezodesk/main.cpp ${piezo_core_message_sources}
    LUPDATE_OPTIONS -no-obsolete
    RESOURCE_PREFIX "/i18n")
