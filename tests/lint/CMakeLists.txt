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
  # The linter on a tree of wrong includes (a toml++ or CGAL include in play/ or edit/, direct or
  # through a scene header; an include up a layer; a stale instruments/ path): all must fail.
  add_test(NAME lint_layers_self_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py --self-test)
endif()
if(Python3_Interpreter_FOUND)
  add_test(NAME lint_heavy_headers
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/heavy_headers.py
                   ${PROJECT_SOURCE_DIR})
endif()
