# core/control: the one PID, closed-loop simulation, tuning, inverses, hysteresis.
# A sub-library of piezocore over piezo_ident.
add_library(piezo_control STATIC)
target_include_directories(piezo_control PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(piezo_control PUBLIC piezo_ident PRIVATE piezo_warnings)
target_sources(piezo_control PRIVATE
    pid.h
    pid.cpp
    prandtl_ishlinskii.h
    prandtl_ishlinskii.cpp
    loop_analysis.h
    loop_analysis.cpp
    closed_loop.h
    closed_loop.cpp
    tuning.h
    tuning.cpp
    open_loop_inverse.h
    open_loop_inverse.cpp
    hysteresis_compensation.h
    hysteresis_compensation.cpp
    performance_limits.h
    performance_limits.cpp
    reference_shaper.h
    reference_shaper.cpp
    linear_program.h
    linear_program.cpp
    reference_design.h
    reference_design.cpp
    motion_profile.h
    motion_profile.cpp
)
target_link_libraries(piezocore PUBLIC piezo_control)
