target_sources(piezocore PRIVATE scpi_tcp_server.h scpi_tcp_server.cpp)
