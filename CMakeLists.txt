cmake_minimum_required(VERSION 3.20)
project(msdsynth VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MSD_WERROR "Treat warnings as errors" OFF)
option(MSD_NATIVE "Tune for this machine (-march=native)" OFF)
add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns falsely on std::string concatenation at -O2/-O3 (GCC bug 105329), and on
  # the move of a boost::container::small_vector (MassDef's coordinates, engine/mass_def.h)
  # inlined into a std::vector's growth: a memcpy of size() elements read as possibly more
  # than the inline room (-Wstringop-overread).
  add_compile_options(-Wno-restrict -Wno-stringop-overread)
endif()
if(MSD_WERROR)
  add_compile_options(-Werror)
endif()
if(MSD_NATIVE)
  add_compile_options(-march=native)
endif()
# Sanitizer builds (scripts/sanitize.sh): e.g. -DMSD_SANITIZE=address,undefined or =thread.
set(MSD_SANITIZE "" CACHE STRING "Build everything with -fsanitize=MSD_SANITIZE")
if(MSD_SANITIZE)
  # -g1: line tables, enough for the reports' file:line stacks, and far cheaper to compile.
  add_compile_options(-fsanitize=${MSD_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${MSD_SANITIZE})
endif()
# The libFuzzer harnesses of tests/fuzz (clang only: CXX=clang++-14). The default build stays
# g++ and replays the harnesses' corpora as ctest tests.
option(MSD_FUZZ "Build the libFuzzer harnesses fuzz_* (needs clang)" OFF)
if(MSD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  # Every target of the fuzz build, the replay_* tests too: engine/limits.h's fuzz-build bound.
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(RTAUDIO REQUIRED IMPORTED_TARGET rtaudio)
pkg_check_modules(RTMIDI REQUIRED IMPORTED_TARGET rtmidi)
pkg_check_modules(SMF REQUIRED IMPORTED_TARGET smf)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)  # OSC (host/osc_*)
pkg_check_modules(JACK IMPORTED_TARGET jack)
pkg_check_modules(ALSA IMPORTED_TARGET alsa)  # librtaudio-dev brings it
pkg_check_modules(LV2 IMPORTED_TARGET lv2)       # lv2/ (the plugin)
pkg_check_modules(LILV IMPORTED_TARGET lilv-0)   # tests/lv2, bench/lv2 (its test host)
find_package(Threads REQUIRED)

# Dependencies point one way (docs/design.md, "Layers"; tests/lint checks it):
# engine, synth, fileformats <- instruments <- render, host, lv2 <- app.
# MSD_AREAS builds a subset (handy while an area is under construction).
set(MSD_AREAS "engine;synth;fileformats;instruments;render;host;lv2;pd;app" CACHE STRING "Areas to build")
foreach(dir ${MSD_AREAS})
  if(dir STREQUAL "lv2")
    # Its build files go beside build/lv2, which holds the bundle alone (LV2_PATH=build/lv2).
    add_subdirectory(lv2 ${CMAKE_BINARY_DIR}/lv2-plugin)
  elseif(dir STREQUAL "pd")
    # Its build files go beside build/pd, which holds the objects and help patches alone.
    add_subdirectory(pd ${CMAKE_BINARY_DIR}/pd-objects)
  elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

enable_testing()
option(MSD_TESTS "Build the tests" ON)
option(MSD_BENCH "Build the benchmarks" ON)
if(MSD_TESTS)
  add_subdirectory(tests)
endif()
if(MSD_BENCH)
  add_subdirectory(bench)
endif()
