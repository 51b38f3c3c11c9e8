piezo_add_test(test_gui GUI SOURCES test_main_window.cpp LIBS piezocore Qt6::Test)
piezo_add_test(test_workspace GUI SOURCES test_workspace.cpp LIBS piezocore Qt6::Test)
piezo_add_test(test_identification_tuning GUI SOURCES test_identification_tuning.cpp
               LIBS piezocore Qt6::Test)
piezo_add_test(test_layout GUI SOURCES test_layout.cpp LIBS piezocore Qt6::Test)
# The same window at a 2x device pixel ratio (high-DPI screens).
gtest_discover_tests(test_layout TEST_PREFIX "HiDpi."
    PROPERTIES ENVIRONMENT "${PIEZO_TEST_ENV};QT_SCALE_FACTOR=2"
    DISCOVERY_TIMEOUT 30)
# The .ts files are complete and a zh_CN window shows no English (reads translations/).
piezo_add_test(test_translations GUI SOURCES test_translations.cpp LIBS piezocore Qt6::Test)
# The layout check again in each shipped translation (longer German words, CJK glyphs);
# gui_test_main installs the translation PIEZO_TEST_LANG names.
foreach(lang zh_CN de)
    gtest_discover_tests(test_layout TEST_PREFIX "${lang}." TEST_FILTER "Layout.EveryPage*"
        PROPERTIES ENVIRONMENT "${PIEZO_TEST_ENV};PIEZO_TEST_LANG=${lang}"
        DISCOVERY_TIMEOUT 30)
endforeach()
# The Position page (issue 21): moves, jogs, stored positions, limits, coarse, STOP.
piezo_add_test(test_position_page GUI SOURCES test_position_page.cpp LIBS piezocore Qt6::Test)
# The session report (issue 23): its model, the PDF through pdftoppm and pdftotext.
piezo_add_test(test_report GUI SOURCES test_report.cpp LIBS piezocore Qt6::Test)
