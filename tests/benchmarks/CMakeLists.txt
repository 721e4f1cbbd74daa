# benchmarks
ug_add_benchmark(NAME bench_input SOURCES bench_input.cpp LIBS ug::input)
