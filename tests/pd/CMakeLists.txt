# Pd vanilla (a real client we did not write) against `msdsynth simulate --answers`: our
# msd objects driven through every msd 0.09 message (docs/pd.md, "Tests").
if(NOT TARGET msd_pd OR NOT TARGET msdsynth)
  return()
endif()
find_program(PD_PROGRAM pd)
if(NOT PD_PROGRAM)
  message(STATUS "tests/pd: pd (puredata-core) not found, the Pd tests are not built")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME pd_vs_simulate
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pd_vs_simulate.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
# The same with one stiffness changed in the script: the comparison must fail.
add_test(NAME pd_vs_simulate_fails_on_change
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pd_vs_simulate.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-break --break)
set_tests_properties(pd_vs_simulate_fails_on_change PROPERTIES WILL_FAIL TRUE)
set_tests_properties(pd_vs_simulate pd_vs_simulate_fails_on_change PROPERTIES TIMEOUT 300)
# [msdsynth~ PRESET] through [writesf~] against `render --float`, every preset and a scene
# that maps a CC and the bend: bit for bit. Pd runs in real time with no audio device (not
# -batch, where [writesf~]'s thread fell behind): about 2.3 s a scene, mostly waiting.
add_test(NAME pd_synth_vs_render
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/synth_vs_render.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/synth)
# Velocity 50 instead of 100 in Pd: three scenes, each must differ.
add_test(NAME pd_synth_vs_render_fails_on_change
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/synth_vs_render.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/synth-break --break
                 string bell ${CMAKE_CURRENT_SOURCE_DIR}/data/string_cc_bend.toml)
set_tests_properties(pd_synth_vs_render_fails_on_change PROPERTIES WILL_FAIL TRUE)
set_tests_properties(pd_synth_vs_render pd_synth_vs_render_fails_on_change PROPERTIES TIMEOUT 120)
# [msdsynth~]'s msd messages and answers (get in every form, the flat lists, infosL, reset,
# restore) in a Pd patch against `simulate --answers`; --break changes one posX in Pd.
add_test(NAME pd_synth_messages
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/synth_messages.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/messages)
add_test(NAME pd_synth_messages_fails_on_change
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/synth_messages.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/messages-break
                 --break)
set_tests_properties(pd_synth_messages_fails_on_change PROPERTIES WILL_FAIL TRUE)
set_tests_properties(pd_synth_messages pd_synth_messages_fails_on_change PROPERTIES TIMEOUT 120)
