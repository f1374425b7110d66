# The plugin through lilv beside the standalone callback, per preset, in one run.
if(NOT TARGET msd_lilv_test_host OR NOT TARGET msd_host)
  return()
endif()
add_executable(bench_lv2 EXCLUDE_FROM_ALL bench_plugin.cpp)
target_link_libraries(bench_lv2 PRIVATE msd_lilv_test_host msd_host benchmark::benchmark)
target_compile_definitions(bench_lv2 PRIVATE MSD_LV2_BUNDLE_DIR="${MSD_LV2_BUNDLE}")
add_dependencies(bench_lv2 msdsynth_lv2)
add_dependencies(bench bench_lv2)
