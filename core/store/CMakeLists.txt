# core/store: the session database (SQLite through QtSql), its crash-safe writer, export
# and import. See docs/data.md.
target_sources(piezocore PRIVATE
    records.h
    schema.h schema.cpp
    store_sql.h
    session_store.h session_store.cpp
    session_writer.h session_writer.cpp
    session_export.h session_export.cpp
    step_import.h step_import.cpp
)
