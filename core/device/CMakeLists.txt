target_sources(piezocore PRIVATE
    device_client.h device_client.cpp
    live_monitor.h live_monitor.cpp)
