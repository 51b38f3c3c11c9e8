piezo_add_test(test_experiment EVENTLOOP SOURCES test_experiment.cpp)
# The closed-loop test, verify's inverse from the session and the lost link (issue 6).
piezo_add_test(test_closed_loop EVENTLOOP SOURCES test_closed_loop.cpp)
# The piezoctl tests run the real binary, and the device tests the real piezosim.
add_dependencies(test_experiment piezoctl piezosim)
add_dependencies(test_closed_loop piezoctl piezosim)
# kill -9 of piezoctl in the middle of a sweep.
piezo_add_test(test_client_killed EVENTLOOP SOURCES test_client_killed.cpp)
add_dependencies(test_client_killed piezoctl piezosim)
