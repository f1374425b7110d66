# Synthesis voices (issue 3). Depends on nothing else in the tree: not on engine/.
add_library(msd_synth STATIC
  oscillator_bank.cpp
)
target_include_directories(msd_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(msd_synth PUBLIC cxx_std_20)
# simd8.h passes 32-byte vectors between always-inline helpers; no ABI is exposed.
target_compile_options(msd_synth PRIVATE -Wno-psabi)
