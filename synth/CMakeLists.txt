# Synthesis voices (issue 3). Depends on nothing else in the tree: not on engine/.
add_library(msd_synth STATIC
  adsr.cpp
  evolving_scale.cpp
  grain_window.cpp
  granular.cpp
  oscillator_bank.cpp
  sine_player.cpp
  sine_voice.cpp
)
target_include_directories(msd_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(msd_synth PUBLIC cxx_std_20)
# simd8.h passes 32-byte vectors between always-inline helpers; no ABI is exposed.
target_compile_options(msd_synth PRIVATE -Wno-psabi)

# Sound-file loading (libsndfile + libsamplerate), off the audio thread. Kept apart so the
# voices above link no I/O library and stay free of their host.
add_library(msd_synth_io STATIC
  io/sound_file.cpp
)
target_link_libraries(msd_synth_io PUBLIC msd_synth PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE)
