add_executable(bench_render EXCLUDE_FROM_ALL bench_render.cpp)
target_link_libraries(bench_render PRIVATE msd_render benchmark::benchmark)
add_dependencies(bench bench_render)
