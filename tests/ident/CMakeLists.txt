# tests for core/ident: piezo_add_test(<name> <sources...>)
piezo_add_test(test_ident_transfer_function SOURCES test_transfer_function.cpp LIBS piezo_ident)
piezo_add_test(test_ident_estimator SOURCES test_estimator.cpp ident_test_data.h LIBS piezo_ident)
