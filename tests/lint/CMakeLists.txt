# Checks on the source itself: no throw outside the reviewed control-path functions.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME lint_audio_path_throws
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/audio_path_throws.py
                   ${PROJECT_SOURCE_DIR})
endif()
if(Python3_Interpreter_FOUND)
  add_test(NAME lint_layers
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py ${PROJECT_SOURCE_DIR})
endif()
