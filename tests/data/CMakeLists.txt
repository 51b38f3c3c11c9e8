# core/data: the live sample buffer and the min/max pyramid the plots draw from.
piezo_add_test(test_data SOURCES test_sample_buffer.cpp test_minmax_trace.cpp)
