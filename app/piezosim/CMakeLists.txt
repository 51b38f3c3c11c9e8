qt_add_executable(piezosim main.cpp)
target_link_libraries(piezosim PRIVATE piezocore piezo_warnings)
