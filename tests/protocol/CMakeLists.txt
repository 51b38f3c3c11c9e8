# core/protocol: the SCPI parser, the line and response assemblers.
piezo_add_test(test_protocol SOURCES test_scpi_parser.cpp)
