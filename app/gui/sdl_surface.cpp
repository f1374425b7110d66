// SDL2 + OpenGL 3 + Dear ImGui (Debian's libimgui-dev with its SDL2 and OpenGL3 backends).
#include "app/gui/sdl_surface.h"

#include <SDL_opengl.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"

namespace msd::gui {

SdlSurface::SdlSurface(const std::string& title, int width, int height) {
  if (SDL_Init(SDL_INIT_VIDEO) != 0)
    throw std::runtime_error(std::string("cannot open the window: ") + SDL_GetError());
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                             height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
  if (!window_) {
    const std::string err = SDL_GetError();
    SDL_Quit();
    throw std::runtime_error("cannot open the window: " + err);
  }
  gl_ = SDL_GL_CreateContext(window_);
  if (!gl_) {
    const std::string err = SDL_GetError();
    SDL_DestroyWindow(window_);
    SDL_Quit();
    throw std::runtime_error("cannot create an OpenGL context: " + err);
  }
  SDL_GL_MakeCurrent(window_, gl_);
  SDL_GL_SetSwapInterval(0);  // paced by the window itself: a missing vsync must not spin
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // nothing written next to the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(window_, gl_);
  ImGui_ImplOpenGL3_Init("#version 130");
}

SdlSurface::~SdlSurface() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  SDL_GL_DeleteContext(gl_);
  SDL_DestroyWindow(window_);
  SDL_Quit();
}

bool SdlSurface::PollEvents(PointerState& p) {
  bool closed = false;
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    ImGui_ImplSDL2_ProcessEvent(&e);
    if (e.type == SDL_QUIT) closed = true;
    if (e.type == SDL_MOUSEMOTION) p.at = {float(e.motion.x), float(e.motion.y)};
    if ((e.type == SDL_MOUSEBUTTONDOWN || e.type == SDL_MOUSEBUTTONUP) &&
        e.button.button == SDL_BUTTON_LEFT) {
      p.at = {float(e.button.x), float(e.button.y)};
      if (e.type == SDL_MOUSEBUTTONDOWN) {
        p.pressed = p.leftDown = true;
        p.pressedAt = p.at;
      }
      if (e.type == SDL_MOUSEBUTTONUP) p.leftDown = false;
    }
    if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) closed = true;
    if (e.type == SDL_KEYDOWN) {
      const SDL_Keycode k = e.key.keysym.sym;
      const bool ctrl = (e.key.keysym.mod & KMOD_CTRL) != 0;
      const bool shift = (e.key.keysym.mod & KMOD_SHIFT) != 0;
      if (k == SDLK_DELETE || k == SDLK_BACKSPACE) p.keyDelete = true;
      if (ctrl && k == SDLK_z) (shift ? p.keyRedo : p.keyUndo) = true;
      if (ctrl && k == SDLK_y) p.keyRedo = true;
      if (ctrl && k == SDLK_s) p.keySave = true;
    }
  }
  return closed;
}

void SdlSurface::BeginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
}

void SdlSurface::RenderFrame(const float background[3]) {
  ImGui::Render();
  int dw = 0, dh = 0;
  SDL_GL_GetDrawableSize(window_, &dw, &dh);
  glViewport(0, 0, dw, dh);
  glClearColor(background[0], background[1], background[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void SdlSurface::Swap() {
  SDL_GL_SwapWindow(window_);
}

void SdlSurface::Size(int& w, int& h) const {
  SDL_GetWindowSize(window_, &w, &h);
}

render::RgbImage SdlSurface::ReadBackBuffer() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_, &w, &h);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  render::RgbImage image(w, h, {0, 0, 0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = &rgb[(static_cast<std::size_t>(h - 1 - y) * w + x) * 3];
      image.Set(x, y, {p[0], p[1], p[2]});
    }
  return image;
}

}  // namespace msd::gui
