# tests/e2e: msdsynth play on a real JACK server (dummy backend), driven by a JACK MIDI test
# client, checked on its recording. Each script starts and stops its own server.
if(NOT TARGET msdsynth OR NOT TARGET msd_host)
  return()  # MSD_AREAS left out app or host
endif()
# OSC with real clients (oscsend, oscdump), headless: no JACK server needed.
add_test(NAME e2e_osc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_osc.sh $<TARGET_FILE:msdsynth>)
set_tests_properties(e2e_osc PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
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
foreach(name notes flood latency errors audio)
  add_test(NAME e2e_jack_${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_e2e.sh ${name})
  # One JACK test at a time: they measure timing (xruns, latency) on shared cores.
  set_tests_properties(e2e_jack_${name} PROPERTIES ENVIRONMENT "${_e2e_env}" RUN_SERIAL TRUE
                       TIMEOUT 120)
endforeach()
