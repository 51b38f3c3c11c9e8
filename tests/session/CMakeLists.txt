# The session layer without widgets: the online model (issue 12) on the embedded controller.
piezo_add_test(test_online_model EVENTLOOP SOURCES test_online_model.cpp)
piezo_add_test(test_app_session_positioning EVENTLOOP SOURCES test_app_session_positioning.cpp)
add_dependencies(test_app_session_positioning piezosim)
# The coarse stick-slip axes through the session (issue 20), on the embedded controller.
piezo_add_test(test_coarse_session EVENTLOOP SOURCES test_coarse_session.cpp)
# Positioning from the window without widgets (issue 21): refusals, jogs, go-to, E-stop.
piezo_add_test(test_positioner EVENTLOOP SOURCES test_positioner.cpp)
# AppSession alone (connect, live buffers, restart, apply and read back, an experiment's
# life) against the embedded controller and piezosim.
piezo_add_test(test_app_session EVENTLOOP SOURCES test_app_session.cpp)
add_dependencies(test_app_session piezosim)
# What a run shows without widgets: the ranges and the report legend's corner.
piezo_add_test(test_run_figures SOURCES test_run_figures.cpp)
