# pd: msd 0.09's objects for Pd vanilla (docs/pd.md), a host beside host/, render/ and lv2/.
# build/pd/ holds msd.pd_linux, msd2D, msd3D and msdND with their help patches, found by
# `pd -path build/pd`; `cmake --install` puts them in lib/pd/extra/msdsynth. Pd's own header
# (m_pd.h, Debian's puredata-dev), no flext.
find_path(PD_INCLUDE_DIR m_pd.h PATH_SUFFIXES pd)
if(NOT PD_INCLUDE_DIR)
  message(STATUS "pd: m_pd.h not found (puredata-dev), the Pd objects are not built")
  return()
endif()
set(MSD_PD_DIR ${CMAKE_BINARY_DIR}/pd CACHE INTERNAL "the Pd objects' directory")
set_target_properties(msd_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(msd_pd_object STATIC msd_object.cpp)
target_link_libraries(msd_pd_object PUBLIC msd_engine)
target_include_directories(msd_pd_object PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(msd_pd_object PROPERTIES POSITION_INDEPENDENT_CODE ON)
set(MSD_PD_OBJECTS "")
# Each object is one Pd class in its own file, as msd's were: its name and its dimensions.
foreach(spec "msd;1" "msd2D;2" "msd3D;3" "msdND;0")
  list(GET spec 0 name)
  list(GET spec 1 dims)
  add_library(msd_pd_${name} MODULE msd_pd.cpp)
  target_compile_definitions(msd_pd_${name} PRIVATE MSD_PD_NAME=${name} MSD_PD_DIMS=${dims} PD)
  target_include_directories(msd_pd_${name} PRIVATE ${PD_INCLUDE_DIR})
  target_link_libraries(msd_pd_${name} PRIVATE msd_pd_object)
  set_target_properties(msd_pd_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name} SUFFIX .pd_linux
                        LIBRARY_OUTPUT_DIRECTORY ${MSD_PD_DIR} CXX_VISIBILITY_PRESET hidden)
  # Pd's symbols are resolved by Pd when it loads the object.
  list(APPEND MSD_PD_OBJECTS msd_pd_${name})
  configure_file(${name}-help.pd ${MSD_PD_DIR}/${name}-help.pd COPYONLY)
endforeach()
# [msdsynth~ SCENE]: the instruments as a signal object, on the ScenePlayer render runs.
set_target_properties(msd_scene msd_play msd_edit msd_analysis msd_synth msd_synth_io msd_delaunay
                      msd_fileformats PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(msd_pd_msdsynth_tilde MODULE msdsynth_tilde.cpp)
target_compile_definitions(msd_pd_msdsynth_tilde PRIVATE PD)
target_include_directories(msd_pd_msdsynth_tilde PRIVATE ${PD_INCLUDE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_pd_msdsynth_tilde PRIVATE msd_instruments msd_pd_object)
set_target_properties(msd_pd_msdsynth_tilde PROPERTIES PREFIX "" OUTPUT_NAME msdsynth~
                      SUFFIX .pd_linux LIBRARY_OUTPUT_DIRECTORY ${MSD_PD_DIR}
                      CXX_VISIBILITY_PRESET hidden)
list(APPEND MSD_PD_OBJECTS msd_pd_msdsynth_tilde)
configure_file(msdsynth~-help.pd ${MSD_PD_DIR}/msdsynth~-help.pd COPYONLY)
add_custom_target(msd_pd ALL DEPENDS ${MSD_PD_OBJECTS})
install(DIRECTORY ${MSD_PD_DIR}/ DESTINATION lib/pd/extra/msdsynth USE_SOURCE_PERMISSIONS
        FILES_MATCHING PATTERN "*.pd_linux" PATTERN "*.pd")
