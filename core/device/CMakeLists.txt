target_sources(piezocore PRIVATE
    device_client.h device_client.cpp
    controller.h controller.cpp
    recorder_stream.h recorder_stream.cpp)
