find_package(GTest REQUIRED)
include(GoogleTest)
# The tests are listed when each test executable is built (POST_BUILD, CMake's default since
# 3.18, stated here): ctest does not run the binaries to list them.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE POST_BUILD)
# Each area keeps its own tests in a subfolder with its own CMakeLists.txt.
file(GLOB _areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${_areas})
  get_filename_component(_name ${area} NAME)
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt AND (NOT DEFINED MSD_TEST_AREAS OR _name IN_LIST MSD_TEST_AREAS))
    add_subdirectory(${area})
  endif()
endforeach()

# MSD_TEST_PCH (CI sets it, scripts/build_flags.sh; issue 25): the test executables of 5
# files or more precompile libstdc++ and GoogleTest once. Those headers are about 100,000 of a
# test file's 120,000 preprocessed lines, and parsing them was about half of its compile time
# (-fsyntax-only 1.9 s of 4.5 s at -O1 with ASan). In the unity build (scripts/build_flags.sh)
# each batch of 16 files includes the precompiled header once.
# In the sanitizer builds (scripts/sanitize.sh) the tests' own code compiles at -O0: it is
# about a third of a test file's compile time at -O1 with ASan, and the time the tests run is
# spent in the libraries, which keep -O1 (docs/design.md, "Build and CI").
option(MSD_TEST_PCH "Precompile libstdc++ and GoogleTest for the larger test executables" OFF)
set(MSD_TEST_PCH_HEADERS <gtest/gtest.h> <algorithm> <array> <atomic> <chrono> <cmath>
    <cstdint> <cstdio> <cstdlib> <cstring> <filesystem> <fstream> <functional> <map> <memory>
    <numeric> <optional> <random> <set> <span> <sstream> <string> <string_view> <thread>
    <unordered_map> <utility> <vector>)
foreach(area ${_areas})
  get_filename_component(_name ${area} NAME)
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt AND (NOT DEFINED MSD_TEST_AREAS OR _name IN_LIST MSD_TEST_AREAS))
    get_property(_targets DIRECTORY ${area} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${_targets})
      get_target_property(_type ${t} TYPE)
      if(NOT _type STREQUAL "EXECUTABLE")
        continue()
      endif()
      if(MSD_SANITIZE)
        target_compile_options(${t} PRIVATE -O0)
      endif()
      get_target_property(_sources ${t} SOURCES)
      list(FILTER _sources INCLUDE REGEX "\\.cpp$")
      list(LENGTH _sources _count)
      if(MSD_TEST_PCH AND _count GREATER_EQUAL 5)
        target_precompile_headers(${t} PRIVATE ${MSD_TEST_PCH_HEADERS})
        if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
          # With the headers precompiled, GCC 12 at -O3 warns falsely on the memcpy of
          # "literal" + std::string&& (tests/cli/cli_util.h's RunMsdsynth, gtest's parameter
          # names in tests/host/test_rt_flock.cpp): the -Warray-bounds and -Wstringop-overflow
          # faces of the bug the top CMakeLists.txt names (GCC bug 105329).
          target_compile_options(${t} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
        endif()
      endif()
    endforeach()
  endif()
endforeach()
