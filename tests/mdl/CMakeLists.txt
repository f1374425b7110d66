# .mdl models (docs/mdl.md): the parser's refusals, and the sample-exact comparison with the
# same models written by hand with Faust's mi.lib, compiled with the installed `faust -double`
# (scripts/setup.sh installs it) at build time.
if(NOT TARGET msd_instruments OR NOT TARGET msd_render)
  return()
endif()
add_executable(test_mdl test_mdl_parser.cpp)
target_link_libraries(test_mdl PRIVATE msd_instruments msd_fileformats GTest::gtest_main)
target_include_directories(test_mdl PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_mdl PRIVATE MSD_MDL_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_mdl)

find_program(FAUST_EXECUTABLE faust)
if(NOT FAUST_EXECUTABLE)
  message(WARNING "tests/mdl: faust not found, test_mdl_faust is not built")
  return()
endif()
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/faust)
set(_headers)
foreach(model linear contact nonlinear clipped strings meshes)
  add_custom_command(
    OUTPUT ${_gen}/faust_${model}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
    COMMAND ${FAUST_EXECUTABLE} -double -cn Faust_${model}
            ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.dsp -o ${_gen}/faust_${model}.h
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.dsp
    COMMENT "faust -double: tests/mdl/data/${model}.dsp")
  list(APPEND _headers ${_gen}/faust_${model}.h)
endforeach()
add_executable(test_mdl_faust test_mdl_faust.cpp ${_headers})
target_include_directories(test_mdl_faust PRIVATE ${_gen} ${PROJECT_SOURCE_DIR})
target_compile_options(test_mdl_faust PRIVATE -Wno-unused-parameter)
target_compile_definitions(test_mdl_faust PRIVATE MSD_MDL_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(test_mdl_faust PRIVATE msd_render msd_instruments GTest::gtest_main)
gtest_discover_tests(test_mdl_faust)
