piezo_add_test(test_core
    SOURCES test_scpi_parser.cpp test_firmware.cpp test_device_address.cpp
    test_firmware_safety.cpp test_coarse.cpp)
piezo_add_test(test_positioning SOURCES test_positioning.cpp)
piezo_add_test(test_saved_settings SOURCES test_saved_settings.cpp)
