# The Debian package (packaging/CMakeLists.txt): CPack builds it into a temporary folder,
# dpkg-deb checks and unpacks it, and the programs run from the unpacked tree.
piezo_add_test(test_deb_package SOURCES test_deb_package.cpp LIBS Qt6::Core)
if(PIEZODESK_BUNDLE_QWT)
    set(piezo_bundles_qwt 1)
else()
    set(piezo_bundles_qwt 0)
endif()
target_compile_definitions(test_deb_package PRIVATE
    PIEZO_CPACK_COMMAND="${CMAKE_CPACK_COMMAND}"
    PIEZO_BUNDLES_QWT=${piezo_bundles_qwt}
    PIEZODESK_VERSION="${PROJECT_VERSION}")
# cpack packs what is built (it builds nothing itself).
add_dependencies(test_deb_package piezodesk piezoctl piezosim)
