# instruments: scenes (model + mapping + MIDI bindings + voices) and their loaders.
# The mapping is the only place where physics meets sound.
add_library(msd_instruments STATIC
  msd_script.cpp
  toml_fields.cpp
  generators.cpp
  flock_generator.cpp
  mesh_generators.cpp
  scene_loader.cpp
  mdl_scene.cpp
  mdl_writer.cpp
  presets.cpp
  preset_table.cpp
  physics.cpp
  listen.cpp
  exciters.cpp
  retune.cpp
  polyphony.cpp
  mpe.cpp
  expression.cpp
  wide_physics.cpp
  voices.cpp
  scene_player.cpp
  edit_mailbox.cpp
  command_gate.cpp
  grab_control.cpp
  mapping.cpp
  tick_budget.cpp
  model_editor.cpp
  scene_writer.cpp
  saved_layout.cpp
  saved_numbers.cpp
)
target_include_directories(msd_instruments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_instruments PUBLIC msd_engine msd_analysis msd_synth msd_synth_io
                      PRIVATE PkgConfig::TOMLPP msd_fileformats)
target_compile_definitions(msd_instruments PRIVATE MSD_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets")
# CGAL (header-only, exact predicates on GMP/MPFR) in a library of its own, so that its flags
# and its compile time stay with delaunay_cgal.cpp, the one file that includes it
# (instruments/delaunay.h).
find_package(CGAL REQUIRED)
add_library(msd_delaunay STATIC delaunay_cgal.cpp)
target_include_directories(msd_delaunay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_delaunay PRIVATE CGAL::CGAL)
target_link_libraries(msd_instruments PRIVATE msd_delaunay)
