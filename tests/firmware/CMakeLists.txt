# core/firmware, the virtual PC/104, driven through its command engine as a host would:
# DAC, servo, recorder, sequences, safety (lock, token, watchdog, stop), the coarse axes.
piezo_add_test(test_firmware SOURCES test_firmware.cpp test_firmware_safety.cpp test_coarse.cpp)
# Positioning on the virtual controller (issue 20) and *SAV / *RCL on its state file.
piezo_add_test(test_positioning SOURCES test_positioning.cpp)
piezo_add_test(test_saved_settings SOURCES test_saved_settings.cpp)
