# core/math: polynomials and their roots, the bottom of the numeric code. A sub-library
# of piezocore (Eigen only) below piezo_ident and piezo_control, so that neither has to
# borrow from the other.
add_library(piezo_math STATIC)
target_include_directories(piezo_math PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(piezo_math PUBLIC Eigen3::Eigen PRIVATE piezo_warnings)
target_sources(piezo_math PRIVATE
    polynomial.h
    polynomial.cpp
)
target_link_libraries(piezocore PUBLIC piezo_math)
