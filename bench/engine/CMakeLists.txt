# Engine benchmarks: `cmake --build build --target bench_engine bench_engine_memory`.
# Not part of the default build or of CI; docs/performance-engine.md has the commands.
add_library(msd_bench_scenes STATIC EXCLUDE_FROM_ALL scenes.cpp)
target_link_libraries(msd_bench_scenes PUBLIC msd_engine)

add_executable(bench_engine EXCLUDE_FROM_ALL bench_engine.cpp bench_series.cpp)
target_link_libraries(bench_engine PRIVATE msd_bench_scenes benchmark::benchmark)
add_dependencies(bench bench_engine)

add_executable(bench_engine_memory EXCLUDE_FROM_ALL bench_memory.cpp)
target_link_libraries(bench_engine_memory PRIVATE msd_bench_scenes)
add_dependencies(bench bench_engine_memory)

add_executable(bench_engine_edit EXCLUDE_FROM_ALL bench_edit.cpp)
target_link_libraries(bench_engine_edit PRIVATE msd_bench_scenes benchmark::benchmark)
add_dependencies(bench bench_engine_edit)

# The flock's cost per tick (docs/performance-engine.md, "The flock").
add_executable(bench_flock EXCLUDE_FROM_ALL bench_flock.cpp)
target_link_libraries(bench_flock PRIVATE msd_instruments benchmark::benchmark)
add_dependencies(bench bench_flock)

# Building big generated scenes up to a playing ScenePlayer (docs/performance.md, "Building
# big scenes"; issue 11's hang class).
add_executable(bench_build EXCLUDE_FROM_ALL bench_build.cpp)
target_link_libraries(bench_build PRIVATE msd_instruments benchmark::benchmark)
add_dependencies(bench bench_build)

# Id -> index lookups (issue 25, finding 6): `bench_engine_ids --benchmark_repetitions=5`.
add_executable(bench_engine_ids EXCLUDE_FROM_ALL bench_ids.cpp)
target_link_libraries(bench_engine_ids PRIVATE msd_engine benchmark::benchmark)
add_dependencies(bench bench_engine_ids)
