# Engine tests: the physics of the report's chapter 4 against hand-derived and analytic values.
if(NOT TARGET msd_instruments)
  message(STATUS "tests/engine: msd_instruments is not in MSD_AREAS, so its tests are not built")
  return()
endif()
add_executable(test_engine
  test_oscillator.cpp
  test_frequency_response.cpp
  test_links.cpp
  test_oriented_scenes.cpp
  test_masses.cpp
  test_structure.cpp
  test_stability.cpp
  test_descriptors_tuning.cpp
  test_msd_script.cpp
  test_plan_install.cpp
  test_kernels.cpp
  test_link_kind.cpp
  test_series_link.cpp
  test_flock.cpp
  test_wide_model.cpp
  test_table_undelete.cpp
  test_hostile_messages.cpp
  test_gather.cpp
  test_model_split.cpp
)
target_link_libraries(test_engine PRIVATE msd_instruments GTest::gtest_main)
gtest_discover_tests(test_engine)

# msd 0.09's words (docs/pd.md): its get forms, lists, infosL and renaming.
add_executable(test_msd_words test_msd_words.cpp)
target_link_libraries(test_msd_words PRIVATE msd_instruments GTest::gtest_main)
gtest_discover_tests(test_msd_words)
