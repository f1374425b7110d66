# app: the `msdsynth` command line.
add_executable(msdsynth
  main.cpp
  output_file.cpp
  simulate.cpp
  render.cpp
  spectrogram.cpp
)
target_include_directories(msdsynth PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(msdsynth PRIVATE msd_instruments msd_render)
# The contract puts the program at build/msdsynth.
set_target_properties(msdsynth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
