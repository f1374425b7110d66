# instruments/play: the player (ScenePlayer) and all it runs on the audio thread: physics,
# mapping, voices, polyphony, exciters, microphones, MPE, the edit mailbox, the tick budget.
# It reads scene/'s definitions (SceneDef) and links no TOML or CGAL of its own.
add_library(msd_play STATIC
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
  grab_control.cpp
  mapping.cpp
  tick_budget.cpp
)
target_include_directories(msd_play PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_play PUBLIC msd_scene msd_engine msd_analysis msd_synth msd_synth_io)
