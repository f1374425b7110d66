# tests/e2e: msdsynth play on a real JACK server (dummy backend), driven by a JACK MIDI test
# client, checked on its recording. Each script starts and stops its own server.
if(NOT TARGET msdsynth OR NOT TARGET msd_host)
  return()  # MSD_AREAS left out app or host
endif()
# The tick budget live: an edit that grows the model past what the clock affords is refused.
add_test(NAME e2e_tick_budget COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_budget.sh
                                      $<TARGET_FILE:msdsynth> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e_tick_budget PROPERTIES TIMEOUT 60)
# OSC with real clients (oscsend, oscdump), headless: no JACK server needed.
add_test(NAME e2e_osc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_osc.sh $<TARGET_FILE:msdsynth>)
set_tests_properties(e2e_osc PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
# OSC time tags with python3-liblo: a future bundle on its tick, a late one at once, the
# pool's overflow counted.
add_test(NAME e2e_osc_timetag COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/osc_timetag.py
                                      $<TARGET_FILE:msdsynth>)
set_tests_properties(e2e_osc_timetag PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
# 10,000 random and malformed OSC packets: no crash, every one refused and counted.
add_test(NAME e2e_osc_malformed COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/osc_malformed.py
                                        $<TARGET_FILE:msdsynth>)
set_tests_properties(e2e_osc_malformed PROPERTIES TIMEOUT 60)
# The stream (oscdump -L) against simulate --answers: 30 masses at 100 Hz, every 2 ticks.
add_test(NAME e2e_osc_vs_simulate COMMAND /usr/bin/python3
                                          ${CMAKE_CURRENT_SOURCE_DIR}/osc_vs_simulate.py
                                          $<TARGET_FILE:msdsynth> 2)
set_tests_properties(e2e_osc_vs_simulate PROPERTIES TIMEOUT 60)
# The Pd vanilla patch docs/pd/msd_mapping.pd, headless, against play --tick external.
add_test(NAME e2e_osc_pd COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/osc_pd.py
                                 $<TARGET_FILE:msdsynth> ${PROJECT_SOURCE_DIR}/docs/pd/msd_mapping.pd)
set_tests_properties(e2e_osc_pd PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
# The flood (10,000 messages a second for 10 s): long, so soak.
add_test(NAME soak_osc_flood COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/osc_flood.py
                                     $<TARGET_FILE:msdsynth>)
set_tests_properties(soak_osc_flood PROPERTIES LABELS soak TIMEOUT 120)
# The edit soak (issue 25 finding 4, issue 28's H08): an hour of 100 Hz OSC edits into a
# 20,000-mass chain; RSS and a get's round trip stay flat. Long, so soak.
add_test(NAME soak_edits COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/edit_soak.py
                                 $<TARGET_FILE:msdsynth>)
set_tests_properties(soak_edits PROPERTIES LABELS soak TIMEOUT 3900)
# The same at 1 kHz (issue 28's soak): an hour of 1,000 edits a second.
add_test(NAME soak_edits_1khz COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/edit_soak.py
                                      $<TARGET_FILE:msdsynth> 3600 60 1000)
set_tests_properties(soak_edits_1khz PROPERTIES LABELS soak TIMEOUT 3900)
if(NOT TARGET PkgConfig::JACK)
  message(STATUS "e2e: libjack not found, the JACK end-to-end tests are not built")
  return()
endif()
add_executable(jack_test_client jack_test_client.cpp)
target_link_libraries(jack_test_client PRIVATE PkgConfig::JACK Threads::Threads)
add_executable(check_recording check_recording.cpp)
target_link_libraries(check_recording PRIVATE msd_fileformats)
# The allocation/lock interposer of tests/host, preloaded into msdsynth on the JACK thread.
add_library(msd_rt_probe_preload MODULE ../host/rt_interpose.cpp)
target_include_directories(msd_rt_probe_preload PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_rt_probe_preload PRIVATE ${CMAKE_DL_LIBS})

set(_e2e_env
  "MSDSYNTH=$<TARGET_FILE:msdsynth>"
  "JACK_TEST_CLIENT=$<TARGET_FILE:jack_test_client>"
  "CHECK_RECORDING=$<TARGET_FILE:check_recording>"
  "RT_PROBE=$<TARGET_FILE:msd_rt_probe_preload>")
foreach(name notes flood latency errors audio osc osclatency channels)
  add_test(NAME e2e_jack_${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_e2e.sh ${name})
  # One JACK test at a time: they measure timing (xruns, latency) on shared cores.
  set_tests_properties(e2e_jack_${name} PROPERTIES ENVIRONMENT "${_e2e_env}" RUN_SERIAL TRUE
                       TIMEOUT 120)
endforeach()
# tests/lib/jack_dummy.sh: its reclaim of JACK's registry frees dead msd-* entries but leaves
# a name another run has locked alone (a second suite on the same machine).
add_test(NAME e2e_jack_reclaim COMMAND bash ${PROJECT_SOURCE_DIR}/tests/lib/test_reclaim.sh)
set_tests_properties(e2e_jack_reclaim PROPERTIES RUN_SERIAL TRUE TIMEOUT 60)
# OSC-in latency: two JACK runs of 10 s, soak (the default suite keeps MIDI's).
set_tests_properties(e2e_jack_osclatency PROPERTIES LABELS soak)
# Issue 29: the 64 x 64 plate on 2 threads for 30 s (bench: long, and it times the machine).
add_test(NAME bench_jack_threads COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_e2e.sh threads)
set_tests_properties(bench_jack_threads PROPERTIES ENVIRONMENT "${_e2e_env}" RUN_SERIAL TRUE
                     TIMEOUT 180 LABELS "soak;bench")
