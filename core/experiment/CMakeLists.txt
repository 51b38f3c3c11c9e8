target_sources(piezocore PRIVATE
    experiment.h experiment.cpp
    procedures.h
    init_step.cpp
    sweep_verify.cpp
    identify.cpp
    closed_loop.cpp
    catalog.h catalog.cpp)
