// The window itself: an SDL2 window with an OpenGL 3 context and Dear ImGui on it, its events
// (the pointer from SDL's events, not ImGui's polled state, which needs keyboard focus that a
// bare X server may never give) and its frames. Main thread only.
#pragma once

#include <SDL.h>
#include <imgui.h>

#include <string>

#include "fileformats/rgb_image.h"

namespace msd::gui {

struct PointerState {
  ImVec2 at{-1, -1};
  bool pressed = false;      // the left button went down since the last frame
  ImVec2 pressedAt{-1, -1};  // where it went down (the pointer may have moved on since)
  bool leftDown = false;
  // Editor keys since the last frame: Delete/Backspace, Ctrl-Z, Ctrl-Y or Ctrl-Shift-Z, Ctrl-S.
  bool keyDelete = false, keyUndo = false, keyRedo = false, keySave = false;
};

class SdlSurface {
 public:
  // Throws std::runtime_error when the window or its context cannot be made.
  SdlSurface(const std::string& title, int width, int height);
  ~SdlSurface();
  SdlSurface(const SdlSurface&) = delete;
  SdlSurface& operator=(const SdlSurface&) = delete;

  // Handles the pending events; true once the window was asked to close.
  bool PollEvents(PointerState& pointer);
  void BeginFrame();
  // Clears to `background` (r, g, b in 0..1) and draws ImGui's frame into the back buffer.
  void RenderFrame(const float background[3]);
  void Swap();
  void Size(int& w, int& h) const;
  // The back buffer just drawn (before Swap), top row first.
  render::RgbImage ReadBackBuffer() const;

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext gl_ = nullptr;
};

}  // namespace msd::gui
