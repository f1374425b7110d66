# instruments: scenes (model + mapping + MIDI bindings + voices), in three libraries that run one
# way (docs/design.md, "Libraries"; tests/lint/layers.py holds it):
#   msd_scene  instruments/scene/  definitions, loaders, writers, generators (toml++, CGAL here only)
#   msd_play   instruments/play/   the player and everything the audio thread runs; uses scene/'s
#                                  definitions, never its TOML or CGAL
#   msd_edit   instruments/edit/   the control thread's side of an edit: the command gate, the
#                                  model editor
# The mapping is the only place where physics meets sound.
add_subdirectory(scene)
add_subdirectory(play)
add_subdirectory(edit)

# The three together, for hosts that take the whole instrument (render, host, lv2, pd, app).
add_library(msd_instruments INTERFACE)
target_link_libraries(msd_instruments INTERFACE msd_scene msd_play msd_edit)
