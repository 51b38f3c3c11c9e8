piezo_add_test(test_gui GUI SOURCES test_main_window.cpp LIBS piezocore Qt6::Test)
piezo_add_test(test_workspace GUI SOURCES test_workspace.cpp LIBS piezocore Qt6::Test)
piezo_add_test(test_identification_tuning GUI SOURCES test_identification_tuning.cpp
               LIBS piezocore Qt6::Test)
