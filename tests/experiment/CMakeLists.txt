piezo_add_test(test_experiment EVENTLOOP SOURCES test_experiment.cpp)
# The piezoctl tests run the real binary, and the device tests the real piezosim.
add_dependencies(test_experiment piezoctl piezosim)
