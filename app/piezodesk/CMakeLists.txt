qt_add_executable(piezodesk WIN32 main.cpp scripted_day.h scripted_day.cpp selftest.h selftest.cpp)
# Qt Test: the self-test presses keys and clicks buttons the way the GUI tests do.
target_link_libraries(piezodesk PRIVATE piezoui piezo_warnings Qt6::Test)
