# A 1,000-mass string as a .mdl (the model mi-gen~ cannot compile, SMC 2019): its load time and
# its render speed through the player (docs/mdl.md). Not in the default build:
# cmake --build build --target bench_mdl.
add_executable(bench_mdl EXCLUDE_FROM_ALL bench_mdl.cpp)
target_link_libraries(bench_mdl PRIVATE msd_render msd_instruments benchmark::benchmark)
add_dependencies(bench bench_mdl)
