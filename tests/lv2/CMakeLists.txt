# tests/lv2: the LV2 plugin in hosts we did not write (lilv in process, lv2_validate, lv2info,
# jalv on JACK) and against `msdsynth render`.
if(NOT TARGET msdsynth_lv2 OR NOT TARGET msdsynth)
  return()
endif()
if(NOT TARGET PkgConfig::LILV)
  message(STATUS "tests/lv2: liblilv-dev not found, the plugin's host tests are not built")
  return()
endif()
add_library(msd_lilv_test_host STATIC lilv_test_host.cpp)
target_include_directories(msd_lilv_test_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_lilv_test_host PUBLIC PkgConfig::LILV PkgConfig::LV2 msd_fileformats)

# The bundle's TTL: lv2_validate (no errors) and lv2info (the contract's ports).
add_test(NAME lv2_validate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bundle.sh ${MSD_LV2_BUNDLE})

# Its own executable: the interposer replaces malloc and operator new process-wide.
add_executable(lv2_host_tests test_lv2_render.cpp test_lv2_state.cpp ../host/rt_interpose.cpp)
target_link_libraries(lv2_host_tests PRIVATE msd_lilv_test_host msd_instruments
                      GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(lv2_host_tests PRIVATE MSD_LV2_BUNDLE_DIR="${MSD_LV2_BUNDLE}"
                           MSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           MSDSYNTH="$<TARGET_FILE:msdsynth>")
add_dependencies(lv2_host_tests msdsynth_lv2 msdsynth)
gtest_discover_tests(lv2_host_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

# jalv end to end on a JACK dummy server (jack_midiseq in, jack_rec out).
add_executable(lv2_gap_check gap_check.cpp)
target_link_libraries(lv2_gap_check PRIVATE msd_fileformats)
# The allocation/lock probe of tests/e2e (tests/host/rt_interpose.cpp), preloaded into jalv: it
# counts what the plugin's run() and work_response() call on JACK's thread.
if(TARGET msd_rt_probe_preload)
  set(_probe $<TARGET_FILE:msd_rt_probe_preload>)
else()
  set(_probe "")
endif()
# In an ASan build (scripts/sanitize.sh) the plugin runs in jalv with ASan's runtime preloaded
# (issue 28's H23: UBSan's misaligned-event read showed only there).
set(_sanitizer_runtime "")
if(MSD_SANITIZE MATCHES "address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _sanitizer_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(_probe "")
endif()
add_test(NAME lv2_jalv_e2e
         COMMAND ${CMAKE_COMMAND} -E env MSD_JALV_SANITIZER_RUNTIME=${_sanitizer_runtime}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_jalv.sh ${MSD_LV2_BUNDLE}
                 $<TARGET_FILE:lv2_gap_check> ${_probe})
set_tests_properties(lv2_jalv_e2e PROPERTIES RUN_SERIAL TRUE TIMEOUT 60)
