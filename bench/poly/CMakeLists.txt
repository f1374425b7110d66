# [scene] polyphony (issue 17): 32 copies of a 200-element 3-D model at 48 kHz, 64-frame blocks.
add_executable(bench_polyphony EXCLUDE_FROM_ALL bench_polyphony.cpp)
target_link_libraries(bench_polyphony PRIVATE msd_instruments benchmark::benchmark)
add_dependencies(bench bench_polyphony)
