# The offline renderer: the scenes' callback path run against MIDI files, into memory.
# The cases of `msdsynth check` (check_case.h) render through it.
add_library(msd_render STATIC offline_render.cpp check_case.cpp)
target_include_directories(msd_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_render PUBLIC msd_instruments msd_fileformats PRIVATE PkgConfig::TOMLPP)
