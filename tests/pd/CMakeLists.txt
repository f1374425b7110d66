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
# [msdsynth~ PRESET] through [writesf~] against `render --float`, every preset: bit for bit.
add_test(NAME pd_synth_vs_render
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/synth_vs_render.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/synth)
set_tests_properties(pd_synth_vs_render PROPERTIES TIMEOUT 1200)
add_test(NAME pd_synth_vs_render_fails_on_change
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/synth_vs_render.py
                 $<TARGET_FILE:msdsynth> ${MSD_PD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/synth-break --break)
set_tests_properties(pd_synth_vs_render_fails_on_change PROPERTIES WILL_FAIL TRUE TIMEOUT 1200)
# Out of the default suite (label pd_signal, `ctest -L pd_signal`): Pd's [writesf~] opens its
# file on its own thread, and in batch mode it may fail or be cut short at quit; the harness
# retries, and one run took 606 s and failed (docs/pd.md, "Tests").
set_tests_properties(pd_synth_vs_render pd_synth_vs_render_fails_on_change PROPERTIES LABELS pd_signal)
