# Issue 29: one 3-D model's tick in the scattering and gathered layouts, on 1 and N threads
# (bench/issue29.sh runs every row of the issue's table from it). Not in the default build:
# cmake --build build --target bench_speed.
if(NOT TARGET msd_instruments)
  return()
endif()
add_executable(bench_speed EXCLUDE_FROM_ALL bench_speed.cpp)
target_compile_definitions(bench_speed PRIVATE MSD_PRESETS="${PROJECT_SOURCE_DIR}/presets")
target_link_libraries(bench_speed PRIVATE msd_instruments benchmark::benchmark)
add_dependencies(bench bench_speed)
