# tests/gui: the model on screen. A unit test of the software rasteriser and the PNG sequence
# of `render --video`, and an end-to-end test of `play --gui` under Xvfb on a JACK dummy
# server, driven with xdotool. CI installs SDL2, ImGui, Xvfb and xdotool (scripts/setup.sh):
# when they are missing the end-to-end test fails loudly, it does not skip.
add_executable(test_gui_raster test_raster.cpp test_element_text.cpp)
target_link_libraries(test_gui_raster PRIVATE msd_gui_core msd_render GTest::gtest_main)
gtest_discover_tests(test_gui_raster)

add_executable(check_gui check_gui.cpp)
target_link_libraries(check_gui PRIVATE msd_fileformats)
add_test(NAME gui_play_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_gui.sh)
set_tests_properties(gui_play_xvfb PROPERTIES
  ENVIRONMENT "MSDSYNTH=$<TARGET_FILE:msdsynth>;CHECK_GUI=$<TARGET_FILE:check_gui>"
  RUN_SERIAL TRUE TIMEOUT 90)

# The editor (docs/editor.md) under Xvfb with xdotool, with no audio device: a 4-mass net by
# mouse, saved and compared through `simulate`. Skips (77) only when Xvfb or xdotool is absent.
add_test(NAME gui_editor_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_editor.sh)
set_tests_properties(gui_editor_xvfb PROPERTIES
  ENVIRONMENT "MSDSYNTH=$<TARGET_FILE:msdsynth>" SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 90)
add_test(NAME gui_editor_3d_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_editor.sh 3d)
set_tests_properties(gui_editor_3d_xvfb PROPERTIES
  ENVIRONMENT "MSDSYNTH=$<TARGET_FILE:msdsynth>" SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 90)
