// `msdsynth play PRESET [--audio-api jack|alsa|pulse|none] [--device N] [--midi-in NAME|all]
//  [--buffer FRAMES] [--rate HZ] [--record OUT.wav] [--seconds S]
//  [--osc-in PORT [--osc-out HOST:PORT] [--osc-every K] [--osc-bind ADDR]]`
// Parses the command line; the session itself is host::RunLiveSession (host/live_session.h).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.h"
#include "app/gui/window.h"
#include "app/gui/window_capture.h"
#include "engine/tick_threads.h"
#include "host/live_session.h"
#include "host/snapshot_feed.h"
#include "instruments/play/physics.h"

namespace msd::app {

namespace {

struct PlayOptions {
  host::LiveOptions live;
  bool gui = false;  // open the window (app/gui/) on this thread; audio runs as without it
  gui::WindowOptions window;
  gui::CaptureOptions capture;  // screenshots and the layout file, for tests and docs
  int newDims = 0;              // --new D: an empty scene of D axes
  int threads = 0;              // --threads N; 0: the scene's [model] threads
  std::string save;             // --save PATH: the editor's Save writes the scene there
  bool noGestures = false;      // play's default; accepted so that it means the same everywhere
  bool saveOver = false;        // --save-over: it may replace the scene's own file
};

// The window as the session's front end.
class GuiFrontEnd : public host::LiveFrontEnd {
 public:
  GuiFrontEnd(gui::WindowOptions options, gui::CaptureOptions capture)
      : options_(std::move(options)), capture_(std::move(capture)) {}
  GuiFrontEnd(gui::WindowOptions options, gui::CaptureOptions capture, std::string savePath,
              bool saveOver, bool startEditing)
      : GuiFrontEnd(std::move(options), std::move(capture)) {
    editor_.savePath = std::move(savePath);
    editor_.saveOver = saveOver;
    editor_.startEditing = startEditing;
  }
  void Describe(ScenePlayer& player, const std::shared_ptr<const Scene>& scene,
                const std::string& name) override {
    scene_ = gui::DescribeScene(player, *scene, name);
    editor_.player = &player;
    editor_.scene = scene;
    if (window_) {
      window_->SetScene(scene_);
      window_->SetEditor(editor_);
    }
  }
  void Open(host::AudioEngine& engine, host::SnapshotFeed& feed, CommandGate& gate) override {
    window_ = std::make_unique<gui::Window>(options_, engine, feed, gate);
    window_->SetScene(scene_);
    window_->SetEditor(editor_);
    if (capture_.Any()) window_->SetFrameHook(&capture_);
  }
  bool Frame(const host::EngineStatus& status) override { return window_->Frame(status); }
  void Finish(const host::EngineStatus& status) override { window_->Finish(status); }
  std::uint64_t Frames() const override { return window_->Frames(); }

 private:
  gui::WindowOptions options_;
  gui::WindowCapture capture_;
  gui::WindowScene scene_;
  gui::EditorSetup editor_;
  std::unique_ptr<gui::Window> window_;
};

int Play(PlayOptions o) {
  if (o.newDims > 0 && !o.live.preset.empty()) {
    std::fprintf(stderr, "msdsynth: play: --new: give a scene or --new, not both\n");
    return 2;
  }
  if (o.newDims == 0 && o.live.preset.empty()) {
    std::fprintf(stderr,
                 "msdsynth: play: a scene (preset, .toml or .msd) or --new 2|3 is needed\n");
    return 2;
  }
  if (!o.save.empty() && !o.gui) {
    std::fprintf(stderr, "msdsynth: play: --save: needs --gui (the editor saves)\n");
    return 2;
  }
  if (o.newDims > 0) o.live.preset = "new:" + std::to_string(o.newDims);  // LoadScene's name
  if (!o.gui) return host::RunLiveSession(o.live, nullptr);
  if (!gui::WindowAvailable()) {
    std::fprintf(stderr, "msdsynth: play: --gui: built without GUI support (SDL2, Dear ImGui)\n");
    return 1;
  }
  GuiFrontEnd window(o.window, o.capture, o.save, o.saveOver, o.newDims > 0 || !o.save.empty());
  return host::RunLiveSession(o.live, &window);
}

}  // namespace

Runner AddPlayCommand(CLI::App& app) {
  auto o = std::make_shared<PlayOptions>();
  CLI::App* cmd = app.add_subcommand("play", "Play a preset live with a MIDI keyboard");
  cmd->add_option("preset", o->live.preset, PresetHelp("scene file"));
  cmd->add_option("--new", o->newDims,
                  "Start from an empty scene of 2 or 3 axes (edit it with --gui)")
      ->check(CLI::IsMember({2, 3}));
  cmd->add_option("--save", o->save,
                  "--gui: the editor's Save (Ctrl-S) writes the scene here (.msd or .toml)");
  cmd->add_flag("--save-over", o->saveOver,
                "--save may be the scene's own file (else Save refuses to replace it)");
  cmd->add_option("--audio-api", o->live.audioApi,
                  "jack, alsa, pulse, or none (no device: a timer thread ticks the model)")
      ->check(CLI::IsMember({"jack", "alsa", "pulse", "none"}));
  cmd->add_option("--device", o->live.device, "Output device number (see `msdsynth devices`)");
  cmd->add_option("--midi-in", o->live.midiIn,
                  "MIDI inputs to connect: all, none (only msdsynth's own port) or part of a name");
  cmd->add_option("--midi-api", o->live.midiApi, "alsa or jack (default: jack on JACK, else alsa)")
      ->check(CLI::IsMember({"jack", "alsa"}));
  cmd->add_option("--buffer", o->live.buffer, "Buffer size in frames")->transform(Finite(16, 8192));
  cmd->add_option("--rate", o->live.rate, "Sample rate (default: the device's)")
      ->transform(Finite(22050, 192000));
  cmd->add_option("--record", o->live.record, "Also record the output to this WAV file");
  cmd->add_option("--seconds", o->live.seconds, "Stop after this many seconds of audio")
      ->transform(Finite(1e-3, 1e7));
  cmd->add_option("--client-name", o->live.clientName, "JACK client / ALSA client name");
  cmd->add_option("--tick", o->live.tick, "external: tick the model on `bang` only (msd's clock)")
      ->check(CLI::IsMember({"external"}));
  cmd->add_option("--osc-in", o->live.oscIn, "Listen for OSC on this UDP port (docs/osc.md)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--osc-out", o->live.oscOut,
                  "Send the OSC stream and answers to HOST:PORT (default: answers to the sender)");
  cmd->add_option("--osc-every", o->live.oscEvery, "Send the model's state every K ticks")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--osc-bind", o->live.oscBind, "Address to listen on (default 127.0.0.1)");
  cmd->add_flag("--quiet", o->live.quiet, "No status line");
  cmd->add_flag("--demo", o->live.demo,
                "Play the scene's [[gesture]] demo (default: silent until played)");
  cmd->add_flag("--no-gestures", o->noGestures,
                "Never play the scene's [[gesture]] demo (the default)")
      ->excludes("--demo");
  cmd->add_flag("--gui", o->gui, "Open a window: see, grab and throw the model (SDL2, Dear ImGui)");
  cmd->add_option("--screenshot", o->capture.screenshot, "--gui: write the last frame to this PNG");
  cmd->add_option("--screenshot-start", o->capture.screenshotStart,
                  "--gui: write a frame 0.5 s after the model appears to this PNG");
  cmd->add_option("--gui-layout", o->capture.layoutFile,
                  "--gui: write each mass's window position to this file (for tests)");
  cmd->add_option("--threads", o->threads,
                  "Threads that tick one model, at the audio thread's priority (default: the "
                  "scene's [model] threads, 1)")
      ->check(CLI::Range(1, TickThreads::kMaxThreads));
  return [o] {
    SetThreadsOverride(o->threads);
    return Play(*o);
  };  // a copy: --new names the scene
}

}  // namespace msd::app
