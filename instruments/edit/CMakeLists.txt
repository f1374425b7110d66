# instruments/edit: the control thread's side of an edit: CommandGate (the tick-budget checks
# and the prepare -> post -> cancel transaction every door uses) and the model editor.
add_library(msd_edit STATIC
  command_gate.cpp
  model_editor.cpp
)
target_include_directories(msd_edit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_edit PUBLIC msd_play msd_scene msd_engine)
