# Stability at the extremes (issue 6): each case of docs/accuracy.md "Stability at the extremes".
# The default run stays under ~30 s; the 10^7-tick soak carries the label `soak` and is left
# out of it: run it with `ctest -L soak` (or `test_extremes --gtest_also_run_disabled_tests
# --gtest_filter='*Soak*'`).
add_executable(test_extremes
  test_limits.cpp
  test_links_extremes.cpp
  test_values_extremes.cpp
  test_long_runs.cpp
  test_accuracy_sweep.cpp
)
target_link_libraries(test_extremes PRIVATE msd_analysis GTest::gtest_main)
gtest_discover_tests(test_extremes TEST_FILTER "-*Soak*" PROPERTIES LABELS extremes)
add_test(NAME extremes_soak COMMAND test_extremes --gtest_filter=*Soak*)
set_tests_properties(extremes_soak PROPERTIES LABELS soak)
