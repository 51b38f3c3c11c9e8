# core/ident: continuous-time transfer functions and their identification.
# A sub-library of piezocore (Eigen + Qt Core only) so its tests build alone.
add_library(piezo_ident STATIC)
target_include_directories(piezo_ident PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(piezo_ident PUBLIC piezo_math Qt6::Core Eigen3::Eigen PRIVATE piezo_warnings)
target_sources(piezo_ident PRIVATE
    transfer_function.h
    transfer_function.cpp
    estimator.h
    estimator.cpp
    estimation_detail.h
    ct_filters.cpp
    srivc.cpp
    output_error.cpp
    starts.cpp
    residuals.h
    residuals.cpp
    model_table.h
    model_table.cpp
    static_fit.h
    static_fit.cpp
    table_io.h
    table_io.cpp
    record_csv.h
    record_csv.cpp
    lti.h
    lti.cpp
    # The CSV reader lives in core/data (identification is its first user); it is built
    # here so that piezo_ident's tests and piezoctl need nothing else.
    ${PROJECT_SOURCE_DIR}/core/data/csv.h
    ${PROJECT_SOURCE_DIR}/core/data/csv.cpp
)
target_link_libraries(piezocore PUBLIC piezo_ident)
