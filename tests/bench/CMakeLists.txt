# Google Benchmark programs: built with the project, never run as tests.
piezo_add_benchmark(bench_firmware SOURCES bench_firmware.cpp)
piezo_add_benchmark(bench_ident SOURCES bench_ident.cpp LIBS piezo_ident)
piezo_add_benchmark(bench_control SOURCES bench_control.cpp LIBS piezo_control)
piezo_add_benchmark(bench_store SOURCES bench_store.cpp)
# One online-model fit (core/session/online_model.h): a 60 s window at 100 Hz.
piezo_add_benchmark(bench_online SOURCES bench_online.cpp)
if(PIEZODESK_BUILD_UI)
    piezo_add_benchmark(bench_live_view SOURCES bench_live_view.cpp LIBS piezoui)
endif()
