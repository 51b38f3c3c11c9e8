# bench tests
piezo_add_benchmark(bench_ident SOURCES bench_ident.cpp LIBS piezo_ident)
