# tick_rate = "audio" through the player's path, beside the Faust mi.lib twin compiled in the
# same binary (needs Debian's faust: scripts/setup.sh installs it). Not in the default build:
# cmake --build build --target bench_audio_rate (docs/performance.md, "Audio rate").
if(NOT TARGET msd_instruments)
  return()
endif()
find_program(FAUST_EXECUTABLE faust)
if(NOT FAUST_EXECUTABLE)
  message(STATUS "bench/audio: faust not found, bench_audio_rate is not built")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/faust)
add_custom_command(
  OUTPUT ${_gen}/faust_string.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/engine/faust_string.py 100 > ${_gen}/string.dsp
  COMMAND ${FAUST_EXECUTABLE} -double -cn FaustString ${_gen}/string.dsp -o ${_gen}/faust_string.h
  DEPENDS ${PROJECT_SOURCE_DIR}/bench/engine/faust_string.py
  COMMENT "faust: the 100-mass mi.lib string")
add_executable(bench_audio_rate EXCLUDE_FROM_ALL bench_audio_rate.cpp ${_gen}/faust_string.h)
target_include_directories(bench_audio_rate PRIVATE ${_gen})
target_compile_definitions(bench_audio_rate PRIVATE
  MSD_CLI_DATA="${PROJECT_SOURCE_DIR}/tests/cli/data")
# The Faust code gets every advantage: -O3 and this machine's instructions.
target_compile_options(bench_audio_rate PRIVATE -O3 -march=native -Wno-unused-parameter)
target_link_libraries(bench_audio_rate PRIVATE msd_instruments benchmark::benchmark)
add_dependencies(bench bench_audio_rate)
