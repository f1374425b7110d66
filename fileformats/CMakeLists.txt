# fileformats: the leaf under every host: WAV, FLAC and MIDI files, PNG pictures, atomic
# output files, spectrograms and the spectrogram regression metric. Nothing else of ours.
add_library(msd_fileformats STATIC
  render_error.cpp
  atomic_file.cpp
  wav_writer.cpp
  wav_reader.cpp
  smf_check.cpp
  midi_file.cpp
  midi_writer.cpp
  spectrogram.cpp
  spectrogram_csv.cpp
  png_io.cpp
  axis_ticks.cpp
  colormap.cpp
  bitmap_font.cpp
  spectrogram_png.cpp
  spectrogram_compare.cpp
  sound_compare.cpp
  compare_png.cpp
  mesh_file.cpp
  mdl_expression.cpp
  mdl_file.cpp
  mdl_macros.cpp
  input_file.cpp
  spectral_features.cpp
)
target_include_directories(msd_fileformats PUBLIC ${PROJECT_SOURCE_DIR})
# Eigen stays private: only spectrogram.cpp's FFT uses it (issue 25).
target_link_libraries(msd_fileformats
  PRIVATE Eigen3::Eigen PkgConfig::SNDFILE PkgConfig::SMF PkgConfig::PNG)

