# app/gui: the model on screen. msd_gui_core (the layout shared by the window and the software
# rasteriser of `render --video`, which needs no SDL) always builds; the window of
# `play --gui` needs SDL2, OpenGL and Dear ImGui, and without them `--gui` says so.
add_library(msd_gui_core STATIC model_view.cpp raster.cpp video.cpp scene_info.cpp window_capture.cpp
            element_text.cpp)
target_include_directories(msd_gui_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_gui_core PUBLIC msd_instruments msd_fileformats)

pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
find_package(OpenGL)
if(SDL2_FOUND AND IMGUI_FOUND AND OpenGL_FOUND)
  add_library(msd_gui STATIC window.cpp sdl_surface.cpp model_drawing.cpp hand.cpp panel.cpp editor.cpp)
  target_link_libraries(msd_gui PUBLIC msd_gui_core msd_host
                        PRIVATE PkgConfig::IMGUI PkgConfig::SDL2 OpenGL::GL ${CMAKE_DL_LIBS})
  set(MSD_GUI_WINDOW ON PARENT_SCOPE)
  message(STATUS "gui: SDL2 ${SDL2_VERSION}, Dear ImGui ${IMGUI_VERSION}: `play --gui` is built")
else()
  add_library(msd_gui STATIC window_stub.cpp)
  target_link_libraries(msd_gui PUBLIC msd_gui_core msd_host)
  set(MSD_GUI_WINDOW OFF PARENT_SCOPE)
  message(STATUS "gui: SDL2/ImGui/OpenGL not found: `play --gui` reports it was built without GUI support")
endif()
