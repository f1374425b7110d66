// Built when SDL2 or Dear ImGui was not found: `play --gui` says so and exits non-zero.
#include <stdexcept>

#include "app/gui/window.h"

namespace msd::gui {

struct Window::Impl {};

bool WindowAvailable() {
  return false;
}

Window::Window(const WindowOptions&, host::AudioEngine&, host::SnapshotFeed&, CommandGate&) {
  throw std::runtime_error("built without GUI support (SDL2 and Dear ImGui were not found)");
}
Window::~Window() = default;
void Window::SetScene(const WindowScene&) {}
void Window::SetEditor(const EditorSetup&) {}
void Window::SetFrameHook(FrameHook*) {}
bool Window::Frame(const host::EngineStatus&) {
  return false;
}
void Window::Finish(const host::EngineStatus&) {}
std::uint64_t Window::Frames() const {
  return 0;
}
double Window::FrameRate() const {
  return 0;
}

}  // namespace msd::gui
