# tests for core/ident: piezo_add_test(<name> <sources...>)
piezo_add_test(test_ident_transfer_function SOURCES test_transfer_function.cpp LIBS piezo_ident)
