target_sources(piezocore PRIVATE
    experiment.h experiment.cpp
    procedures.h
    number_text.h
    init_step.cpp
    sweep_verify.cpp
    identify.cpp
    closed_loop.cpp
    # The kinds: one registry (kinds.cpp), the parameter tables and their reader, the
    # catalog's look-ups, and what one stored run gives another.
    kinds.h kinds.cpp
    catalog.h catalog.cpp
    catalog_detail.h
    parameter_specs.cpp
    parameter_reader.cpp
    stored_runs.h stored_runs.cpp)
