# lv2: msdsynth as an LV2 instrument plugin (docs/plugin.md), a host beside host/ and render/.
# The bundle is build/lv2/msdsynth.lv2/: the shared object, the TTL, the presets and the
# bundled scenes' files; `cmake --install` puts it in lib/lv2.
if(NOT TARGET PkgConfig::LV2)
  message(STATUS "lv2: lv2-dev not found, the plugin is not built")
  return()
endif()
set(MSD_LV2_BUNDLE ${CMAKE_BINARY_DIR}/lv2/msdsynth.lv2 CACHE INTERNAL "the plugin's bundle")
# A shared object: the static libraries it links are built position-independent.
# (msd_fileformats and msd_delaunay: the mesh files and Delaunay meshes of scene files.)
set_target_properties(msd_scene msd_play msd_edit msd_engine msd_analysis msd_synth msd_synth_io msd_delaunay
                      msd_fileformats PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(msdsynth_lv2 MODULE plugin.cpp instrument.cpp instrument_worker.cpp instrument_state.cpp)
target_link_libraries(msdsynth_lv2 PRIVATE msd_instruments PkgConfig::LV2)
set_target_properties(msdsynth_lv2 PROPERTIES PREFIX "" OUTPUT_NAME msdsynth
                      LIBRARY_OUTPUT_DIRECTORY ${MSD_LV2_BUNDLE} CXX_VISIBILITY_PRESET hidden)
# One symbol leaves the plugin; everything it needs is linked in.
target_link_options(msdsynth_lv2 PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map
                    -Wl,--no-undefined)
set_property(TARGET msdsynth_lv2 APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
foreach(ttl manifest.ttl msdsynth.ttl msdsynth-16.ttl presets.ttl)
  configure_file(${ttl} ${MSD_LV2_BUNDLE}/${ttl} COPYONLY)
endforeach()
# The bundled scenes with the files they name (MIDI, source.wav), in their own layout: every
# preset of presets/ (not presets/examples), each with its entry in presets.ttl and
# manifest.ttl (tests/lv2 checks that the three lists agree with presets/).
foreach(scene additive bell bowed delaunay flock granular keys mdlstring membrane scale13 sine string)
  file(GLOB _files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/presets/${scene}/*)
  foreach(f ${_files})
    get_filename_component(_name ${f} NAME)
    configure_file(${f} ${MSD_LV2_BUNDLE}/scenes/${scene}/${_name} COPYONLY)
  endforeach()
endforeach()
install(DIRECTORY ${MSD_LV2_BUNDLE} DESTINATION lib/lv2 USE_SOURCE_PERMISSIONS)
