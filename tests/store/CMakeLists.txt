# tests for core/store: the session database, its writer, export and import.
piezo_add_test(test_store EVENTLOOP
    SOURCES test_schema.cpp test_session_store.cpp test_session_writer.cpp
            test_export_import.cpp store_test_util.h)

# kill -9 for real: the helper streams samples until the test SIGKILLs it.
add_executable(store_crash_writer store_crash_writer.cpp)
target_link_libraries(store_crash_writer PRIVATE piezocore piezo_warnings)
piezo_add_test(test_store_crash EVENTLOOP SOURCES test_store_crash.cpp store_test_util.h)
add_dependencies(test_store_crash store_crash_writer)
target_compile_definitions(test_store_crash PRIVATE
    STORE_CRASH_WRITER="$<TARGET_FILE:store_crash_writer>")

piezo_add_test(test_store_cli EVENTLOOP SOURCES test_cli_store.cpp store_test_util.h)
add_dependencies(test_store_cli piezoctl)

# A session file written by main before the house's second pass opens and reads as before.
piezo_add_test(test_old_session EVENTLOOP SOURCES test_old_session.cpp)
