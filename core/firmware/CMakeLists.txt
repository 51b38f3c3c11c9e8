target_sources(piezocore PRIVATE
    dac.h
    recorder.h recorder.cpp
    sequence.h sequence.cpp
    firmware.h firmware.cpp
    servo_loop.h servo_loop.cpp)
