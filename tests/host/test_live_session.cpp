// A live session as an object (issue 25, host/live_session.h), with --audio-api none: the stream
// is a timer thread calling AudioEngine::Process. The session stops it before the engine goes on
// every exit; were it left running, its next block would call into a freed engine (the
// sanitizers' run stops on that: scripts/sanitize.sh builds host_tests).
#include "host/live_session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "host/audio_engine.h"
#include "host/audio_stream.h"
#include "host/snapshot_feed.h"
#include "instruments/edit/command_gate.h"
#include "instruments/play/scene_player.h"

namespace msd::host {
namespace {

LiveOptions Headless() {
  LiveOptions o;
  o.preset = "sine";
  o.audioApi = "none";
  o.midiIn = "none";
  o.quiet = true;
  return o;
}

// A window that draws `frames` frames and closes, or fails to open; it posts a tick rate
// through the session's gate on its second frame, as the panel does.
class FakeWindow : public LiveFrontEnd {
 public:
  FakeWindow(int frames, bool failOpen) : closeAfter_(frames), failOpen_(failOpen) {}
  void Describe(ScenePlayer&, const std::shared_ptr<const Scene>&, const std::string&) override {
    ++described;
  }
  void Open(AudioEngine&, SnapshotFeed&, CommandGate& gate) override {
    if (failOpen_) throw std::runtime_error("no display");
    gate_ = &gate;
  }
  bool Frame(const EngineStatus& status) override {
    ++frames_;
    if (frames_ == 2) answer = gate_->Scene(SceneCommand{SceneCommand::SetTickRate{150.0}});
    lastFrames = status.frames;
    usleep(5000);
    return frames_ < closeAfter_;
  }
  void Finish(const EngineStatus&) override { finished = true; }
  std::uint64_t Frames() const override { return static_cast<std::uint64_t>(frames_); }

  int described = 0;
  bool finished = false;
  std::string answer = "not posted";
  std::uint64_t lastFrames = 0;

 private:
  int frames_ = 0;
  int closeAfter_;
  bool failOpen_;
  CommandGate* gate_ = nullptr;
};

TEST(LiveSession, ClosingTheWindowEndsTheRunAfterTheStreamRan) {
  FakeWindow window(40, false);
  LiveSession session(Headless(), &window);
  EXPECT_EQ(window.described, 1);  // the first player, before it goes live
  EXPECT_EQ(session.Run(), 0);
  EXPECT_TRUE(window.finished);
  EXPECT_EQ(window.Frames(), 40u);
  EXPECT_GT(window.lastFrames, 0u);  // the timer thread ran the engine meanwhile
  EXPECT_EQ(window.answer, "");      // the gate posted the window's clock setting
}

TEST(LiveSession, AWindowThatCannotOpenStopsTheStreamItStartedAndSaysWhy) {
  FakeWindow window(1, true);
  {
    LiveSession session(Headless(), &window);
    try {
      session.Run();  // the timer thread runs when the window fails
      FAIL() << "Run returned";
    } catch (const HostError& e) {
      EXPECT_STREQ(e.what(), "--gui: no display");
    }
  }  // ~LiveSession: the stream stops before the engine goes
  EXPECT_FALSE(window.finished);
  EXPECT_EQ(RunLiveSession(Headless(), &window), 1);  // the same, as `play --gui` meets it
}

TEST(LiveSession, TickExternalOnAnAudioRateSceneIsRefusedBeforeAnythingOpens) {
  LiveOptions o = Headless();
  o.preset = "bell";
  o.tick = "external";
  EXPECT_THROW(LiveSession(o, nullptr), HostError);
}

}  // namespace
}  // namespace msd::host
