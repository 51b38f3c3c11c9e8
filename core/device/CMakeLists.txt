target_sources(piezocore PRIVATE
    device_client.h device_client.cpp
    live_monitor.h live_monitor.cpp
    recorder_stream.h recorder_stream.cpp)
