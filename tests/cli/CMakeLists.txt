# Tests that run the built `msdsynth` binary against the command-line contract (docs/design.md).
if(NOT TARGET msdsynth)
  message(STATUS "tests/cli: msdsynth is not in MSD_AREAS, so its tests are not built")
  return()
endif()
add_executable(test_cli
  test_simulate.cpp
  test_examples.cpp
  test_compare.cpp
  test_check.cpp
  test_hostile_cli.cpp
  test_hostile_second.cpp
  test_audio_rate.cpp
  test_mdl_cli.cpp
  test_new_user.cpp
  test_channels.cpp
)
target_link_libraries(test_cli PRIVATE GTest::gtest_main msd_fileformats)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_cli PRIVATE
  MSD_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MSD_EXAMPLES="${PROJECT_SOURCE_DIR}/presets/examples"
  MSD_PRESETS="${PROJECT_SOURCE_DIR}/presets"
  MSD_VERSION="${PROJECT_VERSION}")
add_dependencies(test_cli msdsynth)
# The binary under test comes in through the environment (cli_util.h reads MSDSYNTH).
gtest_discover_tests(test_cli PROPERTIES ENVIRONMENT "MSDSYNTH=$<TARGET_FILE:msdsynth>")

# Our own goldens are a `msdsynth check` folder (tests/golden/README.md).
add_test(NAME golden_check COMMAND msdsynth check ${PROJECT_SOURCE_DIR}/tests/golden)
