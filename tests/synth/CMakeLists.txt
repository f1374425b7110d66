add_executable(test_synth
  alloc_counter.cpp
  test_evolving_scale.cpp
  test_granular.cpp
  test_no_alloc.cpp
  test_oscillator_bank.cpp
  test_params.cpp
  test_sine_player.cpp
  test_sound_file.cpp
)
target_link_libraries(test_synth PRIVATE msd_synth msd_synth_io PkgConfig::SNDFILE Eigen3::Eigen
                                         GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_synth)
