# The instruments' end-to-end tests: each bundled preset rendered through RenderOffline (the
# live callback path), its spectrogram checked against a golden in tests/golden/, and the
# behaviour the report describes for it (§5.1.2, §5.1.3, §5.3.2).
add_executable(test_instruments
  instrument_render.cpp
  test_golden.cpp
  test_additive.cpp
  test_granular.cpp
  test_scale13.cpp
  test_render_invariance.cpp
  test_bindings.cpp
  test_edit.cpp
  test_live_controls.cpp
  test_message_order.cpp
  test_hostile_scenes.cpp
  test_hostile_second.cpp
  test_big_scenes.cpp
  test_osc_entries.cpp
  test_model_editor.cpp
  test_editor_references.cpp
  test_save_round_trip.cpp
  test_audio_rate.cpp
  test_membrane_modes.cpp
  test_tick_budget.cpp
  test_polyphony.cpp
  test_mpe.cpp
  test_channels.cpp
  test_polyphony_wide.cpp
  test_polyphony_partials.cpp
  test_runtime.cpp
  test_release.cpp
)
target_link_libraries(test_instruments PRIVATE msd_render msd_analysis GTest::gtest GTest::gtest_main)
# Presets and goldens are read from the source tree, never from the environment.
target_compile_definitions(test_instruments PRIVATE MSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_instruments DISCOVERY_TIMEOUT 30)

# Meshes from outside (issue 18): the Delaunay triangulation (CGAL, instruments/scene/delaunay.h)
# against Euler's counts and the empty-circumcircle property, and the delaunay and mesh
# generators of scene files.
add_executable(test_meshes instrument_render.cpp test_delaunay.cpp test_mesh_scenes.cpp)
target_link_libraries(test_meshes PRIVATE msd_render msd_analysis msd_delaunay GTest::gtest
                                          GTest::gtest_main)
target_compile_definitions(test_meshes PRIVATE MSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_meshes DISCOVERY_TIMEOUT 30)
