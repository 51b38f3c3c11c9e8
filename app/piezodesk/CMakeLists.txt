qt_add_executable(piezodesk WIN32 main.cpp)
target_link_libraries(piezodesk PRIVATE piezoui piezo_warnings)
