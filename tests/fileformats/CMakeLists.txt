add_executable(test_render
  test_wav.cpp
  test_midi.cpp
  test_spectrogram.cpp
  test_spectrogram_files.cpp
  test_spectrogram_compare.cpp
  test_sound_compare.cpp
  test_spectral_features.cpp
  test_output_target.cpp
  test_hostile_files.cpp
  test_mesh_file.cpp
)
target_link_libraries(test_render PRIVATE msd_fileformats GTest::gtest_main)
target_compile_definitions(test_render PRIVATE MSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_render)
