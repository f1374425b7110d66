// The live session: the control loop of `msdsynth play` (and of the OSC and plugin hosts to
// come). The scene runs in the audio callback; this thread reads terminal commands, builds new
// presets, frees old ones, prepares edits, drives an optional front end (the window) and shows
// the status line.
#include "host/live_session.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "host/audio_engine.h"
#include "host/audio_stream.h"
#include "host/midi_input.h"
#include "host/recorder.h"
#include "host/snapshot_feed.h"
#include "host/stop_signal.h"
#include "host/terminal_command.h"
#include "instruments/scene.h"
#include "instruments/scene_edit.h"

namespace msd::host {

namespace {

std::string StatusLine(const EngineStatus& s, std::uint64_t dropped) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "cpu %5.1f%% (max %5.1f%%)  xruns %llu  midi %llu recv %llu drop  guard %llu  "
                "nan %llu  rec-overruns %llu  msd-skipped %llu",
                100 * s.cpuLoadAvg, 100 * s.cpuLoadMax, (unsigned long long)s.xruns,
                (unsigned long long)s.midiReceived, (unsigned long long)dropped,
                (unsigned long long)s.guardEvents, (unsigned long long)s.samplesSanitised,
                (unsigned long long)s.recorderOverruns, (unsigned long long)s.messagesSkipped);
  return buf;
}

// Reads whole lines from stdin without ever blocking the control loop.
class LineReader {
 public:
  // Waits up to timeoutMs for input; returns a complete line when there is one.
  std::optional<std::string> Poll(int timeoutMs) {
    if (auto l = TakeLine()) return l;
    if (eof_) {
      usleep(timeoutMs * 1000);
      return std::nullopt;
    }
    pollfd p{0, POLLIN, 0};
    if (poll(&p, 1, timeoutMs) <= 0) return std::nullopt;
    char buf[512];
    const ssize_t n = read(0, buf, sizeof buf);
    if (n <= 0) {
      if (n == 0 || errno != EINTR) eof_ = true;
      return std::nullopt;
    }
    pending_.append(buf, static_cast<std::size_t>(n));
    return TakeLine();
  }

 private:
  std::optional<std::string> TakeLine() {
    const auto nl = pending_.find('\n');
    if (nl == std::string::npos) return std::nullopt;
    std::string line = pending_.substr(0, nl);
    pending_.erase(0, nl + 1);
    return line;
  }
  std::string pending_;
  bool eof_ = false;
};

}  // namespace

int RunLiveSession(const LiveOptions& o, LiveFrontEnd* frontEnd) {
  InstallStopSignals();
  const bool tty = isatty(2) && !o.quiet;
  auto scene = LoadScene(o.preset);
  if (o.tick == "external") {  // the scene's model, clocked by `bang` (terminal, OSC)
    SceneDef def = scene->Def();
    def.externalClock = true;
    scene = std::make_shared<const Scene>(std::move(def));
  }

  AudioStreamOptions ao;
  ao.api = o.audioApi;
  ao.device = o.device;
  ao.sampleRate = o.rate;
  ao.bufferFrames = o.buffer;
  ao.clientName = o.clientName;
  std::unique_ptr<AudioStream> stream;
  try {
    stream = std::make_unique<AudioStream>(ao);
  } catch (const HostError& e) {
    std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
    return 1;
  }
  const int rate = stream->SampleRate();
  if (rate < 22050 || rate > 192000) {  // the voices' range (synth/sample_rate.h)
    std::fprintf(stderr,
                 "msdsynth: play: the device runs at %d Hz; msdsynth plays at 22050 to 192000 Hz\n",
                 rate);
    return 1;
  }
  EngineConfig config;
  config.sampleRate = rate;
  config.maxBlockFrames = std::max(4096, stream->BufferFrames());
  config.outputChannels = 2;
  config.crossfadeFrames = rate / 100;
  // The window's snapshots: room for large scenes, fixed before the audio thread starts.
  std::unique_ptr<SnapshotFeed> feed;
  if (frontEnd) feed = std::make_unique<SnapshotFeed>(4096, 8192, kMaxDims);
  auto makePlayer = [&](std::shared_ptr<const Scene> s) {
    const std::string file = s->Def().file;
    auto p = std::make_unique<ScenePlayer>(std::move(s), rate, config.maxBlockFrames);
    for (const auto& w : p->Warnings())
      std::fprintf(stderr, "%s: warning: %s\n", file.c_str(), w.c_str());
    if (feed) p->SetTickObserver(feed->Observer());  // real-time safe (snapshot_feed.h)
    return p;
  };
  auto firstPlayer = makePlayer(scene);
  ScenePlayer* livePlayer = firstPlayer.get();  // the player edits are prepared on
  if (feed) feed->SetActive(firstPlayer.get());
  if (frontEnd) frontEnd->Describe(*firstPlayer, *scene, o.preset);  // before it goes live
  AudioEngine engine(config, std::move(firstPlayer));
  std::unique_ptr<Recorder> recorder;
  if (!o.record.empty()) {
    recorder = std::make_unique<Recorder>(o.record, rate, config.outputChannels);
    engine.AttachRecorder(recorder.get());
  }
  if (o.seconds > 0)
    engine.SetFrameLimit(static_cast<std::uint64_t>(std::llround(o.seconds * rate)));
  auto& terminalMidi = engine.AddMidiSource();  // `note`/`off` typed at the terminal

  MidiInputOptions mo;
  mo.api = !o.midiApi.empty() ? o.midiApi : (o.audioApi == "jack" ? "jack" : "alsa");
  mo.select = o.midiIn;
  mo.clientName = mo.api == "jack" ? o.clientName + "-midi" : o.clientName;
  std::unique_ptr<MidiInputs> midi;
  std::string stopReason;
  int exitCode = 0;
  try {
    midi = std::make_unique<MidiInputs>(mo, engine);
    stream->Start(engine);
  } catch (const HostError& e) {
    std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
    midi.reset();
    stream.reset();
    if (recorder) recorder->Stop();
    return 1;
  }
  LiveFrontEnd* window = nullptr;  // open once the stream runs
  if (frontEnd) {
    try {
      frontEnd->Open(engine, *feed);
      window = frontEnd;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "msdsynth: play: --gui: %s\n", e.what());
      stream->Stop();
      midi.reset();
      if (recorder) recorder->Stop();
      return 1;
    }
  }
  std::fprintf(stderr, "msdsynth: play: %s on %s, %d Hz, %d frames", o.preset.c_str(),
               o.audioApi.c_str(), rate, stream->BufferFrames());
  for (const auto& d : midi->Describe()) std::fprintf(stderr, "; MIDI %s", d.c_str());
  std::fprintf(stderr, "\n");

  const auto start = std::chrono::steady_clock::now();
  auto lastStatus = start;
  auto lastProgress = start;
  std::uint64_t lastCallbacks = 0;
  LineReader stdinLines;
  std::unique_ptr<ScenePlayer> pendingPlayer;
  while (stopReason.empty()) {
    if (StopRequested())
      stopReason = StopSignal() == SIGTERM ? "SIGTERM" : "SIGINT";
    else if (engine.Finished())
      stopReason = "end of --seconds";
    else if (AudioStream::Failed() || !stream->Running()) {
      stopReason = "audio stream lost";
      const std::string why =
          AudioStream::Failed() ? AudioStream::FailureText() : "the audio server closed the stream";
      std::fprintf(stderr, "%smsdsynth: play: audio stream lost: %s\n", tty ? "\n" : "",
                   why.c_str());
      exitCode = 1;
    } else {
      // A device that vanishes without an error stops calling back: 2 s of silence from it.
      const std::uint64_t callbacks = engine.ReadStatus().callbacks;
      const auto now = std::chrono::steady_clock::now();
      if (callbacks != lastCallbacks) {
        lastCallbacks = callbacks;
        lastProgress = now;
      } else if (now - lastProgress > std::chrono::seconds(2)) {
        stopReason = "audio stream stalled";
        std::fprintf(stderr, "%smsdsynth: play: audio stream stalled: no callback for 2 s\n",
                     tty ? "\n" : "");
        exitCode = 1;
      }
    }
    if (!stopReason.empty()) break;
    engine.CollectRetired();
    livePlayer->CollectEdits();
    ScenePlayer* const next = pendingPlayer.get();
    if (pendingPlayer && engine.PostPlayer(pendingPlayer)) {
      pendingPlayer.reset();
      livePlayer = next;  // the retired one is freed only by CollectRetired, on this thread
    }
    if (window && !window->Frame(engine.ReadStatus())) stopReason = "window closed";
    if (auto line = stdinLines.Poll(window ? 0 : 20)) {
      try {
        const TerminalCommand c = ParseTerminalCommand(*line);
        using K = TerminalCommand::Kind;
        if (c.kind == K::kScene) {
          if (!engine.PostCommand(c.scene)) std::fprintf(stderr, "command queue full\n");
        } else if (c.kind == K::kNoteOn || c.kind == K::kNoteOff) {
          HostMidiEvent e;
          e.arrivalNs = SteadyNowNs();
          e.status = c.kind == K::kNoteOn ? 0x90 : 0x80;
          e.data1 = c.note;
          e.data2 = c.kind == K::kNoteOn ? c.velocity : 0;
          terminalMidi.TryPush(e);
        } else if (c.kind == K::kPreset) {
          // Built here, off the audio thread; handed over at the top of the next loop.
          auto next = LoadScene(c.preset);
          pendingPlayer = makePlayer(next);
          if (window) {
            feed->SetActive(pendingPlayer.get());
            window->Describe(*pendingPlayer, *next, c.preset);
          }
          std::fprintf(stderr, "%smsdsynth: play: preset %s\n", tty ? "\n" : "", c.preset.c_str());
        } else if (c.kind == K::kEdit) {
          // Resolved and compiled here, on the player's copy of the model; the callback only
          // runs the ops and swaps the plan in (ScenePlayer::PrepareEdit).
          if (!livePlayer->SubmitEdit(
                  c.edit, [&](const SceneCommand& sc) { return engine.PostCommand(sc); }))
            std::fprintf(stderr, "command queue full\n");
        } else if (c.kind == K::kStatus) {
          std::fprintf(stderr, "%s\n",
                       StatusLine(engine.ReadStatus(), engine.MidiDropped()).c_str());
        } else if (c.kind == K::kQuit) {
          stopReason = "quit";
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s%s\n", tty ? "\n" : "", e.what());
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (tty && now - lastStatus > std::chrono::milliseconds(250)) {
      lastStatus = now;
      std::fprintf(stderr, "\r%s ", StatusLine(engine.ReadStatus(), engine.MidiDropped()).c_str());
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (window) {
    window->Finish(engine.ReadStatus());
    std::fprintf(stderr, "msdsynth: play: gui: %llu frames drawn, %.1f fps, %llu snapshots\n",
                 (unsigned long long)window->Frames(), window->Frames() / std::max(wall, 1e-3),
                 (unsigned long long)feed->Published());
  }
  stream->Stop();
  const std::uint64_t midiErrors = midi->Errors();  // RtMidi's own errors and overflows
  midi.reset();
  std::string recordText;
  if (recorder) {
    try {
      recorder->Stop();
      recordText = ", recorded " + std::to_string(recorder->FramesWritten()) + " frames to " +
                   recorder->Path();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
      exitCode = 1;
    }
  }
  const EngineStatus s = engine.ReadStatus();
  std::fprintf(stderr,
               "%smsdsynth: play: stopped (%s) after %.3f s: frames %llu, callbacks %llu, "
               "xruns %llu, midi received %llu dropped %llu, guard %llu, sanitised %llu, "
               "presets %llu, cpu avg %.2f%% max %.2f%%, recorder overruns %llu, "
               "midi-in errors %llu%s\n",
               tty ? "\n" : "", stopReason.c_str(), wall, (unsigned long long)s.frames,
               (unsigned long long)s.callbacks, (unsigned long long)s.xruns,
               (unsigned long long)s.midiReceived, (unsigned long long)engine.MidiDropped(),
               (unsigned long long)s.guardEvents, (unsigned long long)s.samplesSanitised,
               (unsigned long long)s.presetSwitches, 100 * s.cpuLoadAvg, 100 * s.cpuLoadMax,
               (unsigned long long)s.recorderOverruns, (unsigned long long)midiErrors,
               recordText.c_str());
  if (livePlayer->EditsInstalled() + livePlayer->EditsRebuiltInPlace() > 0)
    std::fprintf(stderr, "msdsynth: play: edits installed %llu, rebuilt in place %llu\n",
                 (unsigned long long)livePlayer->EditsInstalled(),
                 (unsigned long long)livePlayer->EditsRebuiltInPlace());
  const SceneCounters sc = livePlayer->Counters();  // the audio thread has stopped
  std::fprintf(stderr,
               "msdsynth: play: msd messages applied %llu, skipped %llu (target gone), "
               "refused %llu (no room reserved)\n",
               (unsigned long long)sc.messagesApplied, (unsigned long long)sc.messagesMissing,
               (unsigned long long)sc.messagesNoRoom);
  return exitCode;
}

}  // namespace msd::host
