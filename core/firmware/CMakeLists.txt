target_sources(piezocore PRIVATE
    dac.h
    firmware.h firmware.cpp
    servo_loop.h servo_loop.cpp)
