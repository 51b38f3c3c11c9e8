target_sources(piezocore PRIVATE
    link.h
    device_address.h device_address.cpp
    io_device_link.h io_device_link.cpp
    tcp_link.h tcp_link.cpp
    serial_link.h serial_link.cpp
    sim_link.h sim_link.cpp
    link_budget.h link_budget.cpp)
