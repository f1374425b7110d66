# Reusable pieces of the offline renderer: WAV and MIDI file I/O, spectrograms and the
# spectrogram regression metric. No engine or synth code here: the render command links both.
add_library(msd_render_io STATIC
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
  spectral_features.cpp
)
target_include_directories(msd_render_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_render_io
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::SNDFILE PkgConfig::SMF PkgConfig::PNG)

# The offline renderer: the scenes' callback path run against MIDI files, into memory.
# The cases of `msdsynth check` (check_case.h) render through it.
add_library(msd_render STATIC offline_render.cpp check_case.cpp)
target_include_directories(msd_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_render PUBLIC msd_instruments msd_render_io PRIVATE PkgConfig::TOMLPP)
