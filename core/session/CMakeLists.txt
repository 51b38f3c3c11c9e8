target_sources(piezocore PRIVATE
    app_session.h app_session.cpp)
