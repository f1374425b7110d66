# instruments: scenes (model + mapping + MIDI bindings + voices) and their loaders.
add_library(msd_instruments STATIC
  msd_script.cpp
)
target_include_directories(msd_instruments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_instruments PUBLIC msd_engine)
