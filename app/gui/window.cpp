// The window of `play --gui`: a frame is the surface's events, the hand, the model's drawing,
// the panel, the hook's look at it, then the pace. Each part is a unit of its own.
#include "app/gui/window.h"

#include "app/gui/editor.h"
#include "app/gui/frame_pacer.h"
#include "app/gui/hand.h"
#include "app/gui/model_drawing.h"
#include "app/gui/model_view.h"
#include "app/gui/panel.h"
#include "app/gui/sdl_surface.h"

namespace msd::gui {

bool WindowAvailable() {
  return true;
}

struct Window::Impl {
  Impl(const WindowOptions& o, host::AudioEngine& e, host::SnapshotFeed& f, CommandGate& g)
      : surface(o.title, o.width, o.height), engine(e), feed(f), gate(g) {}

  // A scene command through the gate; a clock setting it refuses is printed, every refusal
  // counted.
  void Post(const SceneCommand& c) {
    const std::string why = gate.Scene(c);
    if (why.empty()) return;
    if (why != CommandGate::kQueueFull) std::fprintf(stderr, "%s\n", why.c_str());
    ++droppedCommands;
  }

  bool Frame(const host::EngineStatus& status) {
    closed |= surface.PollEvents(pointer);
    const SceneSnapshot& s = feed.Read();
    if (s.serial != 0 && (!fitted || s.dims != view.Dims())) {
      view.Fit(s);
      fitted = true;
    }
    int w = 0, h = 0;
    surface.Size(w, h);
    view.SetCanvas(0, 0, std::max(10.0f, w - kPanelWidth), static_cast<float>(h));
    const auto post = [this](const SceneCommand& c) { Post(c); };
    surface.BeginFrame();
    // Editing, the view stays put: the pointer's place in the model must not drift.
    if (fitted && !hand.Holding() && !editor.Active()) view.Follow(s, 0.05f);
    if (fitted) {
      if (editor.Active())
        hand.Drop();
      else
        hand.Update(s, view, pointer, pacer.Seconds(), post);
      editor.Update(s, view, pointer, gate);
      drawing.Draw(s, view);
      editor.Draw(s, view);
    }
    panel.Draw(s, status, view, w, h, pacer.Fps(), droppedCommands, post, &editor);
    const float background[3] = {kBackground.r / 255.0f, kBackground.g / 255.0f,
                                 kBackground.b / 255.0f};
    surface.RenderFrame(background);
    if (hook)
      hook->OnFrame({[this] { return surface.ReadBackBuffer(); }, w, h, s, view, fitted,
                     pacer.Seconds(), closed, editor.Spots()});
    lastDrawn = closed;
    surface.Swap();
    pacer.FrameDone();
    return !closed;
  }

  SdlSurface surface;
  host::AudioEngine& engine;
  host::SnapshotFeed& feed;
  CommandGate& gate;  // the session's checks, then the queue
  ModelView view;
  ModelDrawing drawing;
  Panel panel;
  Hand hand;
  Editor editor;
  FramePacer pacer;
  PointerState pointer;
  FrameHook* hook = nullptr;
  bool fitted = false, closed = false, lastDrawn = false;
  std::uint64_t droppedCommands = 0;
};

Window::Window(const WindowOptions& options, host::AudioEngine& engine, host::SnapshotFeed& feed,
               CommandGate& gate)
    : impl_(std::make_unique<Impl>(options, engine, feed, gate)) {}
Window::~Window() = default;
void Window::SetScene(const WindowScene& scene) {
  impl_->panel.SetScene(scene);
  impl_->fitted = false;
  impl_->hand.Drop();
}
void Window::SetEditor(const EditorSetup& setup) {
  impl_->editor.Setup(setup);
}
void Window::SetFrameHook(FrameHook* hook) {
  impl_->hook = hook;
}
bool Window::Frame(const host::EngineStatus& status) {
  return impl_->Frame(status);
}
void Window::Finish(const host::EngineStatus& status) {
  if (impl_->lastDrawn) return;
  impl_->closed = true;
  impl_->Frame(status);
}
std::uint64_t Window::Frames() const {
  return impl_->pacer.Frames();
}
double Window::FrameRate() const {
  return impl_->pacer.Fps();
}

}  // namespace msd::gui
