# Fuzz harnesses (issue 11, tests/fuzz/README.md). Each harness is one LLVMFuzzerTestOneInput.
# In every build its corpus (corpus/NAME/) replays as an ordinary ctest test through
# replay_main.cpp; with -DMSD_FUZZ=ON (clang) each also links as a libFuzzer binary fuzz_NAME.
set(_harnesses msd_script scene_toml midi_file sound_file terminal_command live_edits
               osc_packet mesh_file)
foreach(h ${_harnesses})
  foreach(kind replay fuzz)
    if(kind STREQUAL "fuzz" AND NOT MSD_FUZZ)
      continue()
    endif()
    set(t ${kind}_${h})
    if(kind STREQUAL "replay")
      add_executable(${t} fuzz_${h}.cpp replay_main.cpp)
    else()
      add_executable(${t} fuzz_${h}.cpp)
      target_link_options(${t} PRIVATE -fsanitize=fuzzer)
    endif()
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${t} PRIVATE MSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(h STREQUAL "mesh_file")  # a scene and its mesh file: no host
      target_link_libraries(${t} PRIVATE msd_instruments msd_fileformats msd_synth_io)
    else()
      target_link_libraries(${t} PRIVATE msd_host msd_instruments msd_fileformats msd_synth_io)
    endif()
  endforeach()
  add_test(NAME fuzz_corpus_${h}
           COMMAND replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
endforeach()

# The fuzz build's bounds (engine/limits.h): refused there, loaded in every other build.
add_executable(test_fuzz_bounds test_fuzz_bounds.cpp)
target_include_directories(test_fuzz_bounds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_fuzz_bounds PRIVATE msd_instruments GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_fuzz_bounds DISCOVERY_TIMEOUT 30)
