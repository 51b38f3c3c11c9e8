# core/link: device addresses (tcp, serial, the embedded controller) and the recorder's
# plan for a rate-limited line.
piezo_add_test(test_link SOURCES test_device_address.cpp test_link_budget.cpp)
# The embedded controller keeps running across a reconnect.
piezo_add_test(test_sim_reconnect EVENTLOOP SOURCES test_sim_reconnect.cpp)
