// The window of `msdsynth play PRESET --gui` (SDL2 + OpenGL + Dear ImGui): the model drawn
// from the audio thread's snapshot feed, grabbed and thrown with the mouse, and a panel of
// link-group sliders, the tonic, the CCs and the live descriptors. It runs on the main
// (control) thread; everything it sends the audio thread goes through AudioEngine's command
// queue, and it only reads the feed, so the audio callback never waits for it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fileformats/rgb_image.h"
#include "host/audio_engine.h"
#include "host/snapshot_feed.h"
#include "instruments/edit/command_gate.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd::gui {

// False when msdsynth was built without SDL2/ImGui.
bool WindowAvailable();

struct WindowOptions {
  int width = 1000, height = 620;
  std::string title = "msdsynth";
};

class ModelView;

// A panel widget's centre in window pixels, for the layout file of tests.
struct WidgetSpot {
  std::string name;
  float x = 0, y = 0;
};

struct EditorSetup {
  ScenePlayer* player = nullptr;  // the live player (its copy resolves the messages)
  std::shared_ptr<const Scene> scene;
  std::string savePath;   // empty: Save is off
  bool saveOver = false;  // --save-over: Save may replace the scene's own file
  bool startEditing = false;
};

// A frame once drawn, before it is shown, for a FrameHook.
struct FrameView {
  std::function<render::RgbImage()> readBackBuffer;  // the frame's pixels, top row first
  int width, height;                                 // the window, in pixels
  const SceneSnapshot& snapshot;
  const ModelView& view;
  bool fitted;                           // the model is on screen
  double openSeconds;                    // since the window opened
  bool last;                             // the window is closing: the last frame
  const std::vector<WidgetSpot>& spots;  // the editor's panel widgets
};
// Looks at each frame (the captures of tests and docs: window_capture.h). Main thread.
class FrameHook {
 public:
  virtual ~FrameHook() = default;
  virtual void OnFrame(const FrameView& frame) = 0;
};

// What the panel shows of the scene; built on the control thread from the player.
struct WindowScene {
  std::string name;
  double tickRate = 0;
  std::string integrator;  // label, as loaded
  int integratorKind = 0;  // an IntegratorKind, as loaded
  int substeps = 1;
  bool canSwitchIntegrator = false;  // ScenePlayer::CanSwitchIntegrator
  std::vector<LinkGroup> linkGroups;
  struct Cc {
    int cc = 0;
    std::string label;
  };
  std::vector<Cc> ccs;
  bool hasTonic = false;
  float tonic = 60;
};
WindowScene DescribeScene(const ScenePlayer& player, const Scene& scene, const std::string& name);

class Window {
 public:
  // Main thread. Throws std::runtime_error when the window cannot open (no display, or built
  // without GUI support).
  // Every command and edit the window makes goes through `gate` (instruments/edit/command_gate.h:
  // the session's checks, the queue).
  Window(const WindowOptions& options, host::AudioEngine& engine, host::SnapshotFeed& feed,
         CommandGate& gate);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Main thread: a new scene is playing (preset switch); the view refits.
  void SetScene(const WindowScene& scene);
  // Main thread: the scene to edit (app/gui/editor.h), after SetScene: a new document.
  void SetEditor(const EditorSetup& setup);
  // Main thread: `hook` sees every frame from now on (not owned; may be null).
  void SetFrameHook(FrameHook* hook);
  // Main thread: handles events and draws one frame, paced to about 60 frames a second.
  // Returns false once the window was closed.
  bool Frame(const host::EngineStatus& status);
  // Main thread: draws a last frame (FrameView::last), if the window did not close itself.
  void Finish(const host::EngineStatus& status);
  // Frames drawn and their measured rate over the last second.
  std::uint64_t Frames() const;
  double FrameRate() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace msd::gui
