add_executable(bench_synth EXCLUDE_FROM_ALL
  bench_granular.cpp
  bench_oscillator_bank.cpp
)
target_link_libraries(bench_synth PRIVATE msd_synth benchmark::benchmark benchmark::benchmark_main)
add_dependencies(bench bench_synth)
