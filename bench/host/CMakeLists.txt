add_executable(bench_host EXCLUDE_FROM_ALL bench_callback.cpp)
target_link_libraries(bench_host PRIVATE msd_host benchmark::benchmark)
add_dependencies(bench bench_host)
