target_sources(piezocore PRIVATE
    scpi_tcp_server.h scpi_tcp_server.cpp
    scpi_pty_server.h scpi_pty_server.cpp)
target_link_libraries(piezocore PRIVATE util)  # openpty
