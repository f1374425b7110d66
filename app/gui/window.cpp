// SDL2 + OpenGL 3 + Dear ImGui (Debian's libimgui-dev with its SDL2 and OpenGL3 backends).
#include "app/gui/window.h"

#include <SDL.h>
#include <SDL_opengl.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>
#include <stdexcept>

#include "app/gui/model_view.h"
#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "engine/integrator_names.h"
#include "fileformats/atomic_file.h"
#include "fileformats/png_io.h"
#include "instruments/scene.h"

namespace msd::gui {

bool WindowAvailable() {
  return true;
}

namespace {

using Clock = std::chrono::steady_clock;

ImU32 ToImU32(Rgba c) {
  return IM_COL32(c.r, c.g, c.b, c.a);
}

constexpr float kPanelWidth = 320;

}  // namespace

struct Window::Impl {
  Impl(const WindowOptions& o, host::AudioEngine& e, host::SnapshotFeed& f)
      : options(o), engine(e), feed(f) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0)
      throw std::runtime_error(std::string("cannot open the window: ") + SDL_GetError());
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    window = SDL_CreateWindow(o.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                              o.width, o.height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
    if (!window) {
      const std::string err = SDL_GetError();
      SDL_Quit();
      throw std::runtime_error("cannot open the window: " + err);
    }
    gl = SDL_GL_CreateContext(window);
    if (!gl) {
      const std::string err = SDL_GetError();
      SDL_DestroyWindow(window);
      SDL_Quit();
      throw std::runtime_error("cannot create an OpenGL context: " + err);
    }
    SDL_GL_MakeCurrent(window, gl);
    SDL_GL_SetSwapInterval(0);  // paced by Frame() itself: a missing vsync must not spin
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // nothing written next to the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplSDL2_InitForOpenGL(window, gl);
    ImGui_ImplOpenGL3_Init("#version 130");
    opened = Clock::now();
    lastFrame = opened;
    rateStart = opened;
  }

  ~Impl() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    SDL_GL_DeleteContext(gl);
    SDL_DestroyWindow(window);
    SDL_Quit();
  }

  // Reads the back buffer just drawn (before the swap) into a PNG.
  void SaveFramebuffer(const std::string& path) {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(window, &w, &h);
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
    render::WritePng(path, image);
  }

  void WriteLayout(const SceneSnapshot& s) {
    // The one write helper of every output (fileformats/atomic_file.h); a layout that cannot
    // be written is skipped.
    std::optional<render::OutputTarget> target;
    try {
      target.emplace(options.layoutFile);
    } catch (const std::exception&) {
      return;
    }
    std::FILE* f = std::fopen(target->writePath().c_str(), "w");
    if (!f) return;
    int w = 0, h = 0;
    SDL_GetWindowSize(window, &w, &h);
    std::fprintf(f, "window %d %d\n", w, h);
    for (int m = 0; m < s.massCount; ++m) {
      const ScreenPoint p = view.Project(s, m);
      std::fprintf(f, "mass %d %.1f %.1f\n", s.massId[m], p.x, p.y);
    }
    if (std::fclose(f) != 0) return;
    try {
      target->Commit();
    } catch (const std::exception&) {
    }
  }

  // Mouse: grab the nearest mass under the pointer, drag it, throw it on release with the
  // drag's speed over its last 60 ms (SceneCommand::Throw; the engine moves it one tick at
  // that speed and lets go, as msd grabMass).
  void Mouse(const SceneSnapshot& s) {
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mp = pointer;
    const bool overPanel = mp.x >= view.Plot().x + view.Plot().w || io.WantCaptureMouse;
    const double now = std::chrono::duration<double>(Clock::now() - opened).count();
    const bool clicked = pressed;
    pressed = false;
    if (!held && clicked && !overPanel) {
      int best = -1;
      float bestD = 4.0f * view.MassRadius() + 8.0f;
      for (int m = 0; m < s.massCount; ++m) {
        if (!s.mobile[m]) continue;
        const ScreenPoint p = view.Project(s, m);
        const float d = std::hypot(p.x - mp.x, p.y - mp.y);
        if (d < bestD) bestD = d, best = m;
      }
      if (best >= 0) {
        held = true;
        heldId = s.massId[best];
        heldDepth = view.Project(s, best).depth;
        SceneCommand::Grab c;
        c.mass = heldId;
        view.Unproject(mp.x, mp.y, heldDepth, c.point.at, c.point.axes);
        Post(c);
        // Model time is the recording's time (tick / tick rate): tests line the two up.
        std::fprintf(stderr, "msdsynth: gui: grab mass %d at %.3f s\n", heldId, s.Seconds());
        trail.clear();
        trail.push_back({now, mp.x, mp.y});
        lastSent = mp;
      }
    } else if (held && leftDown) {
      if (mp.x != lastSent.x || mp.y != lastSent.y) {
        SceneCommand::MoveGrab c;
        view.Unproject(mp.x, mp.y, heldDepth, c.point.at, c.point.axes);
        Post(c);
        lastSent = mp;
      }
      trail.push_back({now, mp.x, mp.y});
      while (trail.size() > 2 && now - trail.front().t > 0.06) trail.pop_front();
    } else if (held) {
      held = false;
      SceneCommand::Throw c;
      view.Unproject(mp.x, mp.y, heldDepth, c.point.at, c.point.axes);
      trail.push_back({now, mp.x, mp.y});
      const Sample& a = trail.front();
      const double dt = now - a.t;
      if (dt > 1e-3 && now - lastMoveTime(mp) < 0.1) {
        float from[3];
        std::int8_t axes[3];
        view.Unproject(a.x, a.y, heldDepth, from, axes);
        for (int i = 0; i < 3; ++i)
          if (c.point.axes[i] >= 0) c.speed[i] = static_cast<float>((c.point.at[i] - from[i]) / dt);
      }
      Post(c);
      ++throws;
      std::fprintf(stderr, "msdsynth: gui: throw mass %d at %.3f s, speed %.3g %.3g %.3g /s\n",
                   heldId, s.Seconds(), c.speed[0], c.speed[1], c.speed[2]);
    }
    // Right drag turns a 3-D model.
    if (view.Dims() == 3 && ImGui::IsMouseDragging(1) && !io.WantCaptureMouse) {
      view.yaw += io.MouseDelta.x * 0.01f;
      view.pitch = std::clamp(view.pitch + io.MouseDelta.y * 0.01f, -1.5f, 1.5f);
    }
    if (io.MouseWheel != 0 && !io.WantCaptureMouse)
      view.zoom = std::clamp(view.zoom * std::pow(1.1f, io.MouseWheel), 0.1f, 20.0f);
  }
  // The time of the newest pointer move in the trail (a pointer held still, then let go,
  // throws nothing).
  double lastMoveTime(ImVec2 at) const {
    for (auto it = trail.rbegin(); it != trail.rend(); ++it)
      if (it->x != at.x || it->y != at.y) return it->t;
    return trail.empty() ? 0.0 : trail.front().t;
  }

  void Post(const SceneCommand& c) {
    if (!engine.PostCommand(c)) ++droppedCommands;
  }

  void DrawModel(const SceneSnapshot& s) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ModelView::Rect plot = view.Plot();
    dl->AddRectFilled({plot.x, plot.y}, {plot.x + plot.w, plot.y + plot.h}, ToImU32(kBackground));
    points.resize(static_cast<std::size_t>(s.massCount));
    for (int m = 0; m < s.massCount; ++m) points[m] = view.Project(s, m);
    for (int l = 0; l < s.linkCount; ++l) {
      const ScreenPoint& a = points[s.linkMass[2 * l]];
      const ScreenPoint& b = points[s.linkMass[2 * l + 1]];
      dl->AddLine({a.x, a.y}, {b.x, b.y}, ToImU32(kLinkColour), 1.5f);
    }
    order.resize(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return points[a].depth < points[b].depth; });
    const float r = view.MassRadius();
    for (int m : order) {
      dl->AddCircleFilled({points[m].x, points[m].y}, r,
                          ToImU32(MassColour(s.colour[m], s.mobile[m] != 0)), 20);
      if (m == s.grabbed)
        dl->AddCircleFilled({points[m].x, points[m].y}, r * 0.45f, IM_COL32(30, 200, 255, 255), 12);
    }
    if (view.HasBars()) {  // N-D: a bar per axis, the shown pair marked
      const ModelView::Rect b = view.Bars();
      dl->AddRectFilled({b.x, b.y}, {b.x + b.w, b.y + b.h}, IM_COL32(26, 28, 36, 255));
      const int bm = BarMassOf(s);
      const float slot = b.w / s.dims, mid = b.y + 0.5f * b.h;
      dl->AddLine({b.x, mid}, {b.x + b.w, mid}, ToImU32(kLinkColour));
      for (int a = 0; a < s.dims && bm >= 0; ++a) {
        const float v = std::clamp(s.Position(bm, a) / view.BarRange(), -1.0f, 1.0f);
        const float h = 0.45f * b.h * v;
        const float x0 = b.x + a * slot + 0.15f * slot;
        dl->AddRectFilled({x0, std::min(mid, mid - h)},
                          {x0 + 0.7f * slot, std::max(mid, mid - h) + 1},
                          ToImU32(MassColour(s.dims > 1 ? float(a) / (s.dims - 1) : 0, true)));
        if (a == view.axisX || a == view.axisY)
          dl->AddRectFilled({x0, b.y + b.h - 6}, {x0 + 0.7f * slot, b.y + b.h - 3},
                            IM_COL32(30, 200, 255, 255));
      }
    }
  }
  // The model's clock and scheme (SceneCommand::SetTickRate, SetIntegrator): the model's
  // time is its ticks, so the tick rate speeds the whole instrument up or down.
  void TickControls() {
    if (ImGui::SliderFloat("tick Hz", &tickRate, 10.0f, 4000.0f, "%.0f",
                           ImGuiSliderFlags_Logarithmic)) {
      Post(SceneCommand::SetTickRate{tickRate});
    }
    const auto& kIntegrators = kIntegratorLabels;  // in IntegratorKind order
    if (!scene.canSwitchIntegrator) {              // too large to switch without allocating
      ImGui::Text("integrator %s", scene.integrator.c_str());
      return;
    }
    bool changed = ImGui::Combo("integrator", &integrator, kIntegrators.data(),
                                static_cast<int>(kIntegrators.size()));
    changed |= ImGui::SliderInt("substeps", &substeps, 1, 8);
    if (changed) {
      Post(SceneCommand::SetIntegrator{static_cast<IntegratorKind>(integrator), substeps});
    }
  }

  static int BarMassOf(const SceneSnapshot& s) {
    if (s.grabbed >= 0) return s.grabbed;
    for (int m = 0; m < s.massCount; ++m)
      if (s.mobile[m]) return m;
    return s.massCount > 0 ? 0 : -1;
  }

  void Panel(const SceneSnapshot& s, const host::EngineStatus& st) {
    int w = 0, h = 0;
    SDL_GetWindowSize(window, &w, &h);
    ImGui::SetNextWindowPos({static_cast<float>(w) - kPanelWidth, 0});
    ImGui::SetNextWindowSize({kPanelWidth, static_cast<float>(h)});
    ImGui::Begin("msdsynth", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::Text("%s: %d-D, %d masses, %d links", scene.name.c_str(), s.dims, s.massCount,
                s.linkCount);
    TickControls();
    ImGui::Text("t = %.2f s   display %.0f fps", s.Seconds(), fps);
    ImGui::Text("cpu %.1f%% (max %.1f%%)  xruns %llu", 100 * st.cpuLoadAvg, 100 * st.cpuLoadMax,
                static_cast<unsigned long long>(st.xruns));
    if (droppedCommands) ImGui::Text("commands dropped: %llu", (unsigned long long)droppedCommands);
    if (view.Dims() == 3) {
      ImGui::SliderFloat("yaw", &view.yaw, -3.14f, 3.14f);
      ImGui::SliderFloat("pitch", &view.pitch, -1.5f, 1.5f);
    }
    if (view.Dims() > 3) {
      ImGui::SliderInt("axis x", &view.axisX, 0, view.Dims() - 1);
      ImGui::SliderInt("axis y", &view.axisY, 0, view.Dims() - 1);
    }
    ImGui::SliderFloat("zoom", &view.zoom, 0.1f, 10.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    if (!scene.linkGroups.empty() &&
        ImGui::CollapsingHeader("Link groups", ImGuiTreeNodeFlags_DefaultOpen)) {
      for (std::size_t g = 0; g < scene.linkGroups.size(); ++g) {
        ImGui::PushID(static_cast<int>(g));
        ImGui::Text("%s (%zu links)", scene.linkGroups[g].name.c_str(),
                    scene.linkGroups[g].links.size());
        float* v = groupValues[g].data();
        const float* init = groupInit[g].data();
        static const char* kNames[3] = {"K", "D", "L0"};
        for (int p = 0; p < 3; ++p) {
          const float hi = std::max(4.0f * init[p], p == 2 ? 1.0f : 1e-3f);
          if (ImGui::SliderFloat(kNames[p], &v[p], 0.0f, hi, "%.4g")) {
            // p is CcParam kStiffness, kDamping, kRestLength in turn
            Post(SceneCommand::SetLinkGroup{static_cast<int>(g), static_cast<CcParam>(p), v[p]});
          }
        }
        ImGui::PopID();
      }
    }
    if (scene.hasTonic || !scene.ccs.empty()) {
      if (ImGui::CollapsingHeader("Controls", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (scene.hasTonic && ImGui::SliderFloat("tonic (MIDI)", &tonic, 24.0f, 96.0f, "%.1f")) {
          Post(SceneCommand::SetTonic{tonic});
        }
        for (std::size_t i = 0; i < scene.ccs.size(); ++i) {
          ImGui::PushID(1000 + static_cast<int>(i));
          if (ImGui::SliderInt(scene.ccs[i].label.c_str(), &ccValues[i], 0, 127)) {
            Post(SceneCommand::ControlChange{scene.ccs[i].cc, static_cast<float>(ccValues[i])});
          }
          ImGui::PopID();
        }
      }
    }
    if (ImGui::CollapsingHeader("Descriptors (5.2)", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::Text("axis   mean x   std x   mean v   std v");
      for (int a = 0; a < s.dims && a < 13; ++a)
        ImGui::Text("%2d  %+7.3f  %6.3f  %+7.4f  %6.4f", a + 1, s.meanPosition[a], s.stdPosition[a],
                    s.meanSpeed[a], s.stdSpeed[a]);
      ImGui::Text("links: mean L %.3f, std L %.3f", s.meanLength, s.stdLength);
    }
    ImGui::TextWrapped("Left: grab, drag, throw a mass. Wheel: zoom.%s",
                       view.Dims() == 3 ? " Right drag: turn." : "");
    ImGui::End();
  }

  bool Frame(const host::EngineStatus& status) {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      ImGui_ImplSDL2_ProcessEvent(&e);
      if (e.type == SDL_QUIT) closed = true;
      // The pointer from SDL's events, not ImGui's polled state: that one needs keyboard focus,
      // which a bare X server (no window manager) may never give.
      if (e.type == SDL_MOUSEMOTION) pointer = {float(e.motion.x), float(e.motion.y)};
      if ((e.type == SDL_MOUSEBUTTONDOWN || e.type == SDL_MOUSEBUTTONUP) &&
          e.button.button == SDL_BUTTON_LEFT) {
        pointer = {float(e.button.x), float(e.button.y)};
        if (e.type == SDL_MOUSEBUTTONDOWN) pressed = leftDown = true;
        if (e.type == SDL_MOUSEBUTTONUP) leftDown = false;
      }
      if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) closed = true;
    }
    const SceneSnapshot& s = feed.Read();
    if (s.serial != 0 && (!fitted || s.dims != view.Dims())) {
      view.Fit(s);
      fitted = true;
    }
    int w = 0, h = 0;
    SDL_GetWindowSize(window, &w, &h);
    view.SetCanvas(0, 0, std::max(10.0f, w - kPanelWidth), static_cast<float>(h));

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    if (fitted && !held) view.Follow(s, 0.05f);
    if (fitted) {
      Mouse(s);
      DrawModel(s);
    }
    Panel(s, status);
    ImGui::Render();
    int dw = 0, dh = 0;
    SDL_GL_GetDrawableSize(window, &dw, &dh);
    glViewport(0, 0, dw, dh);
    glClearColor(kBackground.r / 255.0f, kBackground.g / 255.0f, kBackground.b / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    const auto now = Clock::now();
    if (fitted && !startShot && now - opened > std::chrono::milliseconds(500)) {
      startShot = true;
      if (!options.screenshotStart.empty()) SaveFramebuffer(options.screenshotStart);
    }
    // The layout follows the view (it recentres on a drifting model): rewritten 10 times a
    // second, atomically, so a test can aim at a mass's current position.
    if (startShot && !options.layoutFile.empty() &&
        now - lastLayout > std::chrono::milliseconds(100)) {
      lastLayout = now;
      WriteLayout(s);
    }
    if (closed && !shotWritten && !options.screenshot.empty()) {
      SaveFramebuffer(options.screenshot);
      shotWritten = true;
    }
    SDL_GL_SwapWindow(window);

    ++frames;
    ++rateFrames;
    if (now - rateStart >= std::chrono::seconds(1)) {
      fps = rateFrames / std::chrono::duration<double>(now - rateStart).count();
      rateFrames = 0;
      rateStart = now;
    }
    // About 60 frames a second (at least the 50 the display needs), without a vsync.
    const auto next = lastFrame + std::chrono::microseconds(16600);
    if (next > Clock::now())
      SDL_Delay(static_cast<Uint32>(
          std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count()));
    lastFrame = std::max(next, Clock::now() - std::chrono::milliseconds(50));
    return !closed;
  }

  void SetScene(const WindowScene& sc) {
    scene = sc;
    groupValues.clear();
    groupInit.clear();
    for (const LinkGroup& g : scene.linkGroups) {
      std::array<float, 3> v = {static_cast<float>(g.stiffness), static_cast<float>(g.damping),
                                static_cast<float>(g.hasRestLength ? g.restLength : 0.2)};
      groupValues.push_back(v);
      groupInit.push_back(v);
    }
    ccValues.assign(scene.ccs.size(), 64);
    tonic = scene.tonic;
    tickRate = static_cast<float>(scene.tickRate);
    integrator = scene.integratorKind;
    substeps = scene.substeps;
    fitted = false;
    held = false;
  }

  WindowOptions options;
  host::AudioEngine& engine;
  host::SnapshotFeed& feed;
  SDL_Window* window = nullptr;
  SDL_GLContext gl = nullptr;
  ModelView view;
  WindowScene scene;
  std::vector<std::array<float, 3>> groupValues, groupInit;
  std::vector<int> ccValues;
  float tonic = 60;
  float tickRate = 100;
  int integrator = 0, substeps = 1;
  bool fitted = false, closed = false, startShot = false, shotWritten = false;
  Clock::time_point opened, lastFrame, rateStart, lastLayout;
  std::uint64_t frames = 0, rateFrames = 0, droppedCommands = 0, throws = 0;
  double fps = 0;
  std::vector<ScreenPoint> points;
  std::vector<int> order;
  struct Sample {
    double t;
    float x, y;
  };
  std::deque<Sample> trail;
  bool held = false;
  int heldId = -1;
  float heldDepth = 0;
  ImVec2 lastSent{0, 0};
  ImVec2 pointer{-1, -1};
  bool pressed = false, leftDown = false;
};

Window::Window(const WindowOptions& options, host::AudioEngine& engine, host::SnapshotFeed& feed)
    : impl_(std::make_unique<Impl>(options, engine, feed)) {}
Window::~Window() = default;
void Window::SetScene(const WindowScene& scene) {
  impl_->SetScene(scene);
}
bool Window::Frame(const host::EngineStatus& status) {
  return impl_->Frame(status);
}
void Window::Finish(const host::EngineStatus& status) {
  if (impl_->shotWritten) return;
  impl_->closed = true;
  impl_->Frame(status);
}
std::uint64_t Window::Frames() const {
  return impl_->frames;
}
double Window::FrameRate() const {
  return impl_->fps;
}

}  // namespace msd::gui
