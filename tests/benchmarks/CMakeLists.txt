# benchmarks
ug_add_benchmark(NAME bench_input SOURCES bench_input.cpp LIBS ug::input)
ug_add_benchmark(NAME bench_sim SOURCES bench_sim.cpp LIBS ug::sim)
if(TARGET ug::ui)
    ug_add_benchmark(NAME bench_ui SOURCES bench_ui.cpp LIBS ug::ui)
endif()
ug_add_benchmark(NAME bench_store SOURCES bench_store.cpp LIBS ug::core)
