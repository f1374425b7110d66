// The window of `msdsynth play PRESET --gui` (SDL2 + OpenGL + Dear ImGui): the model drawn
// from the audio thread's snapshot feed, grabbed and thrown with the mouse, and a panel of
// link-group sliders, the tonic, the CCs and the live descriptors. It runs on the main
// (control) thread; everything it sends the audio thread goes through AudioEngine's command
// queue, and it only reads the feed, so the audio callback never waits for it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "host/audio_engine.h"
#include "host/snapshot_feed.h"
#include "instruments/scene_player.h"

namespace msd::gui {

// False when msdsynth was built without SDL2/ImGui.
bool WindowAvailable();

struct WindowOptions {
  int width = 1000, height = 620;
  std::string title = "msdsynth";
  std::string screenshot;       // written from the framebuffer when the window closes
  std::string screenshotStart;  // written once the model has been shown for 0.5 s
  std::string layoutFile;       // "mass ID X Y" per mass, window pixels, once, with screenshotStart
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
  Window(const WindowOptions& options, host::AudioEngine& engine, host::SnapshotFeed& feed);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Main thread: a new scene is playing (preset switch); the view refits.
  void SetScene(const WindowScene& scene);
  // Main thread: handles events and draws one frame, paced to about 60 frames a second.
  // Returns false once the window was closed.
  bool Frame(const host::EngineStatus& status);
  // Main thread: draws a last frame and writes WindowOptions::screenshot, if not done yet.
  void Finish(const host::EngineStatus& status);
  // Frames drawn and their measured rate over the last second.
  std::uint64_t Frames() const;
  double FrameRate() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace msd::gui
