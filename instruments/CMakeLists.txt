# instruments: scenes (model + mapping + MIDI bindings + voices) and their loaders.
# The mapping is the only place where physics meets sound.
add_library(msd_instruments STATIC
  msd_script.cpp
  toml_fields.cpp
  generators.cpp
  scene_loader.cpp
  presets.cpp
  physics.cpp
  listen.cpp
  exciters.cpp
  retune.cpp
  polyphony.cpp
  voices.cpp
  scene_player.cpp
  edit_mailbox.cpp
  grab_control.cpp
  mapping.cpp
  tick_budget.cpp
  model_editor.cpp
  scene_writer.cpp
  saved_numbers.cpp
)
target_include_directories(msd_instruments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_instruments PUBLIC msd_engine msd_analysis msd_synth msd_synth_io PRIVATE PkgConfig::TOMLPP)
target_compile_definitions(msd_instruments PRIVATE MSD_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets")
