target_sources(piezocore PRIVATE
    app_session.h app_session.cpp
    servo_design.h servo_design.cpp
    online_model.h online_model.cpp
    positioner.h positioner.cpp
    run_figures.h run_figures.cpp
    session_report.h session_report.cpp)
