target_sources(piezocore PRIVATE
    sample_buffer.h sample_buffer.cpp
    minmax_trace.h minmax_trace.cpp
    background.h
    stall_monitor.h)
