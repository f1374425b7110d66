# app: the `msdsynth` command line.
add_executable(msdsynth
  main.cpp
  output_file.cpp
  simulate.cpp
  render.cpp
  spectrogram.cpp
  accuracy.cpp
  compare.cpp
  comparison_json.cpp
  check.cpp
  export.cpp
  junit_report.cpp
  presets.cpp
  progress.cpp
)
target_compile_definitions(msdsynth PRIVATE MSD_VERSION="${PROJECT_VERSION}")
target_include_directories(msdsynth PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(msdsynth PRIVATE msd_instruments msd_render PkgConfig::TOMLPP Threads::Threads)
# The contract puts the program at build/msdsynth.
# The live host: `play` and `devices`.
target_sources(msdsynth PRIVATE play.cpp devices.cpp)
target_link_libraries(msdsynth PRIVATE msd_host)
set_target_properties(msdsynth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(msdsynth PRIVATE msd_analysis)
# The model on screen: `play --gui` and `render --video` (app/gui/).
add_subdirectory(gui)
target_link_libraries(msdsynth PRIVATE msd_gui)
