target_sources(piezocore PRIVATE
    app_session.h app_session.cpp
    servo_design.h servo_design.cpp
    online_model.h online_model.cpp
    positioner.h positioner.cpp)
