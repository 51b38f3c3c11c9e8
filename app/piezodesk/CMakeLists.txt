qt_add_executable(piezodesk WIN32 main.cpp scripted_day.h scripted_day.cpp)
target_link_libraries(piezodesk PRIVATE piezoui piezo_warnings)
