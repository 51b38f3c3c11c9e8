piezo_add_test(test_gui GUI SOURCES test_main_window.cpp)
