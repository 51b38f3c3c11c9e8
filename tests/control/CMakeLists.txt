# tests for core/control: piezo_add_test(<name> <sources...>)
piezo_add_test(test_control_pid SOURCES test_pid.cpp LIBS piezo_control)
piezo_add_test(test_control_loop SOURCES test_closed_loop.cpp test_loop_analysis.cpp
    LIBS piezo_control)
piezo_add_test(test_control_tuning SOURCES test_tuning.cpp test_open_loop_inverse.cpp
    LIBS piezo_control)
piezo_add_test(test_control_hysteresis SOURCES test_prandtl_ishlinskii.cpp
    test_hysteresis_compensation.cpp LIBS piezo_control)

# piezoctl simulate-pid and tune, run as a user runs them.
piezo_add_test(test_control_cli SOURCES test_cli.cpp LIBS piezo_ident Qt6::Core)
add_dependencies(test_control_cli piezoctl)

# The four hysteresis-compensation figures on core/plant's virtual plant.
piezo_add_test(test_control_plant SOURCES test_plant_compensation.cpp LIBS piezocore)

# The RHP-zero limit, the reference path and the two-degree-of-freedom design.
piezo_add_test(test_control_two_dof SOURCES test_two_dof.cpp LIBS piezo_control)
# ... on the device: commands, bumpless switching, the measured step on piezosim.
piezo_add_test(test_control_two_dof_device EVENTLOOP SOURCES test_two_dof_device.cpp)
add_dependencies(test_control_two_dof_device piezosim)
# ... and the hysteresis feedforward on the device: commands, positioning, tracking.
piezo_add_test(test_control_hysteresis_device SOURCES test_hysteresis_device.cpp LIBS piezocore)
