# piezocore: everything that does not draw. Qt Core/Network/SerialPort/Sql and Eigen
# only - no Widgets, no Qwt - so the GUI, piezoctl, piezosim and the headless tests
# all run the same code. Each role folder adds its sources with target_sources().
add_library(piezocore STATIC)
target_include_directories(piezocore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(piezocore
    PUBLIC Qt6::Core Qt6::Network Qt6::SerialPort Qt6::Sql Eigen3::Eigen
    PRIVATE piezo_warnings)
target_compile_definitions(piezocore PUBLIC
    PIEZODESK_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(piezocore PUBLIC Threads::Threads)

foreach(role math protocol ident control plant firmware server link device data experiment store session)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${role}/CMakeLists.txt)
        add_subdirectory(${role})
    endif()
endforeach()
