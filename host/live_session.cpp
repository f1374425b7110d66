// The live session: the control loop of `msdsynth play` (docs/design.md, "The session, the gate
// and the doors"). The scene runs in the audio callback; this thread polls the doors (terminal,
// OSC, the window), builds new presets, frees old ones and shows the status line. LiveSession
// owns the stream, the engine, the recorder and the doors, and stops them in its destructor.
#include "host/live_session.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "host/audio_engine.h"
#include "host/audio_stream.h"
#include "host/headless_stream.h"
#include "host/live_doors.h"
#include "host/midi_input.h"
#include "host/osc_sender.h"
#include "host/osc_stream.h"
#include "host/recorder.h"
#include "host/snapshot_feed.h"
#include "host/stop_signal.h"
#include "host/terminal_command.h"
#include "instruments/edit/command_gate.h"
#include "instruments/play/scene_edit.h"
#include "instruments/play/tick_budget.h"
#include "instruments/scene/scene.h"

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

// The session's scene: a preset, with --tick external's clock.
std::shared_ptr<const Scene> SessionScene(const LiveOptions& o) {
  auto scene = LoadScene(o.preset);
  if (o.tick != "external") return scene;
  SceneDef def = scene->Def();  // the scene's model, clocked by `bang` (terminal, OSC)
  // An audio-rate model ticks every sample (its one clock); before issue 25 the flag was taken
  // and ignored there, and `bang` did nothing.
  if (def.clock.Audio())
    throw HostError("--tick external: " + o.preset +
                    " ticks at the audio rate (tick_rate = \"audio\"): a tick every sample, never "
                    "on bang");
  def.clock.kind = Clock::Kind::kExternal;  // ticks_every's N is kept, as before
  return std::make_shared<const Scene>(std::move(def));
}

// Waits up to timeoutMs for any of `fds` to be readable (none: sleeps).
void WaitForAny(const std::vector<int>& fds, int timeoutMs) {
  std::vector<pollfd> p;
  for (int fd : fds) p.push_back({fd, POLLIN, 0});
  poll(p.data(), static_cast<nfds_t>(p.size()), timeoutMs);
}

constexpr int kIdleWaitMs = 20;  // the loop's wait when no door paces it

}  // namespace

// The audio device, or with --audio-api none a timer thread in its place. Outside the
// anonymous namespace: it is a member of LiveSession::Impl, a class with external linkage.
class SessionStream {
 public:
  SessionStream(const LiveOptions& o, int channels) {
    if (o.audioApi == "none") {
      timer_ = std::make_unique<HeadlessStream>(o.rate > 0 ? o.rate : 48000, o.buffer, channels);
      return;
    }
    AudioStreamOptions ao;
    ao.api = o.audioApi;
    ao.device = o.device;
    ao.sampleRate = o.rate;
    ao.bufferFrames = o.buffer;
    ao.clientName = o.clientName;
    ao.channels = channels;
    stream_ = std::make_unique<AudioStream>(ao);
  }
  bool Headless() const { return timer_ != nullptr; }
  int SampleRate() const { return timer_ ? timer_->SampleRate() : stream_->SampleRate(); }
  int BufferFrames() const { return timer_ ? timer_->BufferFrames() : stream_->BufferFrames(); }
  void Start(AudioEngine& engine) { timer_ ? timer_->Start(engine) : stream_->Start(engine); }
  void Stop() { timer_ ? timer_->Stop() : stream_->Stop(); }  // never throws; again: nothing
  bool Running() const { return timer_ ? timer_->Running() : stream_->Running(); }

 private:
  std::unique_ptr<AudioStream> stream_;
  std::unique_ptr<HeadlessStream> timer_;
};

struct LiveSession::Impl final : SessionControl {
  Impl(const LiveOptions& options, LiveFrontEnd* frontEnd);
  ~Impl() override { StopStreams(); }

  // SessionControl: what the doors ask.
  CommandGate& Gate() override { return *gate; }
  void SwitchPreset(const std::string& name) override;
  void Stop(const std::string& reason) override {
    if (stopReason.empty()) stopReason = reason;
  }
  std::string StatusText() const override;

  std::unique_ptr<ScenePlayer> MakePlayer(std::shared_ptr<const Scene> s);
  void WarnCost(const TickBudget& cost, const std::string& file) const;
  void CreateEngine();
  void Start();
  void PrintBanner() const;
  int Loop();
  void CheckStream();
  void WarnClamp();
  void HandOver();
  void WaitForDoors();
  void DrawStatus();
  std::uint64_t StopStreams();
  void Report(double wallSeconds, std::uint64_t midiErrors, const std::string& recordText) const;
  void ReportPlayer() const;
  std::string StopRecorder();

  const LiveOptions o;
  LiveFrontEnd* const frontEnd;
  const bool tty;
  std::shared_ptr<const Scene> scene;
  SessionStream stream;  // opened here, started by Start, stopped by StopStreams
  const int rate, bufferFrames;
  EngineConfig config;
  std::unique_ptr<SnapshotFeed> feed;  // the window's snapshots
  std::unique_ptr<OscDoor> osc;        // before the players, whose ticks feed its stream
  std::unique_ptr<AudioEngine> engine;
  ScenePlayer* livePlayer = nullptr;  // the player edits are prepared on
  std::unique_ptr<CommandGate> gate;
  std::unique_ptr<Recorder> recorder;  // stopped after the stream, finalised by Run
  std::unique_ptr<MidiInputs> midi;
  std::unique_ptr<ScenePlayer> pendingPlayer;
  std::optional<TickBudget> nextBudget;  // the pending player's, for the gate at its handover
  std::unique_ptr<WindowDoor> window;    // open once the stream runs
  std::unique_ptr<TerminalDoor> terminal;
  std::vector<LiveDoor*> doors;  // polled in this order: the window, OSC, the terminal
  bool statusInPlace = false;
  bool clampWarned = false;  // the polyphony clamp warning, written once
  std::uint64_t lastCallbacks = 0;
  std::chrono::steady_clock::time_point lastProgress, lastStatus;
  std::string stopReason;
  int exitCode = 0;
};

LiveSession::Impl::Impl(const LiveOptions& options, LiveFrontEnd* fe)
    : o(options),
      frontEnd(fe),
      tty(isatty(2) && !options.quiet),
      scene(SessionScene(options)),
      // Two outputs as always (a mono scene on both); a wider scene opens one a channel (JACK:
      // out_1 ... out_N, host/jack_stream.h).
      stream(options, std::max(2, scene->Def().channels)),
      rate(stream.SampleRate()),
      bufferFrames(stream.BufferFrames()) {
  if (rate < 22050 || rate > 192000)  // the voices' range (synth/sample_rate.h)
    throw HostError("the device runs at " + std::to_string(rate) +
                    " Hz; msdsynth plays at 22050 to 192000 Hz");
  config.sampleRate = rate;
  config.maxBlockFrames = std::max(4096, bufferFrames);
  config.outputChannels = std::max(2, scene->Def().channels);
  config.crossfadeFrames = rate / 100;
  // The window's snapshots and OSC's ring: room for large scenes, fixed before the audio thread.
  if (frontEnd) feed = std::make_unique<SnapshotFeed>(4096, 8192, kMaxDims);
  if (o.oscIn > 0) osc = std::make_unique<OscDoor>(o, scene->Def(), rate, bufferFrames);
  CreateEngine();
  if (!o.record.empty()) {
    recorder = std::make_unique<Recorder>(o.record, rate, config.outputChannels);
    engine->AttachRecorder(recorder.get());
  }
  if (o.seconds > 0)
    engine->SetFrameLimit(static_cast<std::uint64_t>(std::llround(o.seconds * rate)));
  // With a keyboard on stdin the status line is not drawn over in place (typed text would run
  // into it): `status` prints it.
  statusInPlace = tty && !isatty(STDIN_FILENO);
  terminal = std::make_unique<TerminalDoor>(*this, engine->AddMidiSource(), tty, statusInPlace);
  if (osc) osc->Connect(*this, engine->AddMidiSource());  // /note
  if (osc) engine->SetBlockHook(&osc->Stream());
}

// The first player, the engine around it, and the gate every door posts through.
void LiveSession::Impl::CreateEngine() {
  auto first = MakePlayer(scene);
  livePlayer = first.get();
  // What a tick of this model costs here, so that a live clock it cannot afford is refused.
  TickBudget budget = TickBudget::Of(*first, MeasureTickCost(scene, rate));
  WarnCost(budget, scene->Def().file);
  if (feed) feed->SetActive(first.get());
  if (frontEnd) frontEnd->Describe(*first, scene, o.preset);  // before it goes live
  engine = std::make_unique<AudioEngine>(config, std::move(first));
  // Every door's commands and edits go through one gate (instruments/edit/command_gate.h): the
  // tick budget's checks, then the queue (at once, or stamped for a sample); a refused edit is
  // taken back from the player's copy.
  AudioEngine& e = *engine;
  gate = std::make_unique<CommandGate>(
      *livePlayer,
      [&e](const SceneCommand& c, std::int64_t atSample) {
        return atSample >= 0 ? e.PostCommandAt(c, atSample) : e.PostCommand(c);
      },
      std::move(budget));
}

std::unique_ptr<ScenePlayer> LiveSession::Impl::MakePlayer(std::shared_ptr<const Scene> s) {
  const std::string file = s->Def().file;
  auto p = std::make_unique<ScenePlayer>(std::move(s), rate, config.maxBlockFrames);
  if (!o.demo) p->SkipGestures();  // silent until played (docs/play.md)
  for (const auto& w : p->Warnings())
    std::fprintf(stderr, "%s: warning: %s\n", file.c_str(), w.c_str());
  // Real-time safe (snapshot_feed.h, osc_stream.h).
  std::function<void(const ScenePlayer&)> shown = feed ? feed->Observer() : nullptr;
  OscStream* sent = osc ? &osc->Stream() : nullptr;
  // Called only on the ticks either wants (the audio rate keeps its batch path between).
  std::int64_t every = 0;
  if (shown) every = SnapshotFeed::EveryTicks(p->TickRate());
  if (sent && sent->Every() > 0) every = std::gcd(every, std::int64_t{sent->Every()});
  if (shown || sent)
    p->SetTickObserver(
        [shown, sent](const ScenePlayer& player) {
          if (shown) shown(player);
          if (sent) sent->OnTick(player);
        },
        std::max<std::int64_t>(every, 1));
  if (sent) sent->SetActive(p.get());
  return p;
}

// A scene whose ticks alone pass the budget plays, with a word at load (H17).
void LiveSession::Impl::WarnCost(const TickBudget& cost, const std::string& file) const {
  if (const double load = cost.LoadAt(0); load > kTickBudget)
    std::fprintf(stderr,
                 "%s: warning: its ticks take about %.0f %% of the audio thread (at most %.0f "
                 "%%): expect dropouts; lower the tick rate or the model's size\n",
                 file.c_str(), 100 * load, 100 * kTickBudget);
}

void LiveSession::Impl::SwitchPreset(const std::string& name) {
  // Built here, off the audio thread; handed over at the top of the next loop.
  auto next = LoadScene(name);
  pendingPlayer = MakePlayer(next);
  nextBudget = TickBudget::Of(*pendingPlayer, MeasureTickCost(next, rate));
  WarnCost(*nextBudget, next->Def().file);
  if (window) {
    feed->SetActive(pendingPlayer.get());
    frontEnd->Describe(*pendingPlayer, next, name);
  }
  std::fprintf(stderr, "%smsdsynth: play: preset %s\n", tty ? "\n" : "", name.c_str());
}

std::string LiveSession::Impl::StatusText() const {
  std::string text = StatusLine(engine->ReadStatus(), engine->MidiDropped());
  if (osc) text += "\n" + osc->StatusText();
  return text;
}

// The MIDI inputs and the stream; then the window, once the stream runs. Throws HostError.
void LiveSession::Impl::Start() {
  MidiInputOptions mo;
  mo.api = !o.midiApi.empty() ? o.midiApi : (o.audioApi == "jack" ? "jack" : "alsa");
  mo.select = o.midiIn;
  mo.clientName = mo.api == "jack" ? o.clientName + "-midi" : o.clientName;
  if (!stream.Headless()) midi = std::make_unique<MidiInputs>(mo, *engine);
  stream.Start(*engine);
  if (frontEnd) {
    window = std::make_unique<WindowDoor>(*frontEnd, *engine, *feed, *this);
    doors.push_back(window.get());
  }
  if (osc) doors.push_back(osc.get());
  doors.push_back(terminal.get());
}

void LiveSession::Impl::PrintBanner() const {
  std::fprintf(stderr, "msdsynth: play: %s on %s, %d Hz, %d frames", o.preset.c_str(),
               o.audioApi.c_str(), rate, bufferFrames);
  if (midi)
    for (const auto& d : midi->Describe()) std::fprintf(stderr, "; MIDI %s", d.c_str());
  if (osc)
    std::fprintf(stderr, "; OSC in %s:%d%s%s", o.oscBind.c_str(), o.oscIn,
                 o.oscOut.empty() ? "" : ", out ", o.oscOut.c_str());
  std::fprintf(stderr, "\n");
  if (!o.quiet) std::fprintf(stderr, "%s\n", SceneBanner(scene->Def()).c_str());
}

// Until a stop: the stream's health, the handover of a new preset, then every door.
int LiveSession::Impl::Loop() {
  const auto start = std::chrono::steady_clock::now();
  lastProgress = lastStatus = start;
  while (stopReason.empty()) {
    CheckStream();
    WarnClamp();
    if (!stopReason.empty()) break;
    engine->CollectRetired();
    livePlayer->CollectEdits();
    HandOver();
    WaitForDoors();
    for (LiveDoor* door : doors) door->Poll();
    DrawStatus();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (window) window->Finish(wall);
  const std::uint64_t midiErrors = StopStreams();
  const std::string recordText = StopRecorder();
  Report(wall, midiErrors, recordText);
  return exitCode;
}

// A signal, the end of --seconds, or a stream that failed, closed or stalled.
void LiveSession::Impl::CheckStream() {
  if (StopRequested()) {
    Stop(StopSignal() == SIGTERM ? "SIGTERM" : "SIGINT");
  } else if (engine->Finished()) {
    Stop("end of --seconds");
  } else if (AudioStream::Failed() || !stream.Running()) {
    const std::string why =
        AudioStream::Failed() ? AudioStream::FailureText() : "the audio server closed the stream";
    std::fprintf(stderr, "%smsdsynth: play: audio stream lost: %s\n", tty ? "\n" : "", why.c_str());
    Stop("audio stream lost");
    exitCode = 1;
  } else {
    // A device that vanishes without an error stops calling back: 2 s of silence from it.
    const std::uint64_t callbacks = engine->ReadStatus().callbacks;
    const auto now = std::chrono::steady_clock::now();
    if (callbacks != lastCallbacks) {
      lastCallbacks = callbacks;
      lastProgress = now;
    } else if (now - lastProgress > std::chrono::seconds(2)) {
      std::fprintf(stderr, "%smsdsynth: play: audio stream stalled: no callback for 2 s\n",
                   tty ? "\n" : "");
      Stop("audio stream stalled");
      exitCode = 1;
    }
  }
}

void LiveSession::Impl::WarnClamp() {
  if (const EngineStatus st = engine->ReadStatus(); st.notesClamped > 0 && !clampWarned) {
    // [scene] polyphony: the audio thread counts; the warning is written here, once.
    clampWarned = true;
    std::fprintf(stderr,
                 "%smsdsynth: play: polyphony: note %d is above the playable range: clamped "
                 "to note %d\n",
                 tty ? "\n" : "", st.firstClampedNote, st.clampedToNote);
  }
}

// A preset built by SwitchPreset goes live when the engine takes it; the gate follows it.
void LiveSession::Impl::HandOver() {
  ScenePlayer* const next = pendingPlayer.get();
  if (pendingPlayer && engine->PostPlayer(pendingPlayer)) {
    pendingPlayer.reset();
    livePlayer = next;  // the retired one is freed only by CollectRetired, on this thread
    gate->SetPlayer(*livePlayer, std::move(nextBudget));
  }
}

// Until a door's descriptor is readable or one is due; not at all when a door paces the loop.
void LiveSession::Impl::WaitForDoors() {
  std::vector<int> fds;
  int waitMs = kIdleWaitMs;
  const std::int64_t now = SteadyNowNs();
  for (const LiveDoor* door : doors) {
    if (door->Paces()) waitMs = 0;
    if (const int fd = door->Fd(); fd >= 0) fds.push_back(fd);
    if (const std::int64_t due = door->DueNs(); due != LiveDoor::kNotDue)
      waitMs = static_cast<int>(std::clamp<std::int64_t>((due - now) / 1000000, 0, waitMs));
  }
  WaitForAny(fds, waitMs);
}

void LiveSession::Impl::DrawStatus() {
  const auto now = std::chrono::steady_clock::now();
  if (!statusInPlace || now - lastStatus <= std::chrono::milliseconds(250)) return;
  lastStatus = now;
  std::fprintf(stderr, "\r%s%s ", StatusLine(engine->ReadStatus(), engine->MidiDropped()).c_str(),
               osc ? ("  " + osc->StatusText()).c_str() : "");
}

// The stream first (no more callbacks into the engine, which the stream outlives), then the
// MIDI inputs. Returns RtMidi's own errors and overflows. Again: nothing more.
std::uint64_t LiveSession::Impl::StopStreams() {
  stream.Stop();
  const std::uint64_t errors = midi ? midi->Errors() : 0;
  midi.reset();
  return errors;
}

// The recorded file finalised: ", recorded N frames to PATH", or "" (an error: exit 1).
std::string LiveSession::Impl::StopRecorder() {
  if (!recorder) return "";
  try {
    recorder->Stop();
    return ", recorded " + std::to_string(recorder->FramesWritten()) + " frames to " +
           recorder->Path();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
    exitCode = 1;
    return "";
  }
}

void LiveSession::Impl::Report(double wall, std::uint64_t midiErrors,
                               const std::string& recordText) const {
  const EngineStatus s = engine->ReadStatus();
  std::fprintf(stderr,
               "%smsdsynth: play: stopped (%s) after %.3f s: frames %llu, callbacks %llu, "
               "xruns %llu, midi received %llu dropped %llu, guard %llu, sanitised %llu, "
               "presets %llu, cpu avg %.2f%% max %.2f%%, recorder overruns %llu, "
               "midi-in errors %llu%s\n",
               tty ? "\n" : "", stopReason.c_str(), wall, (unsigned long long)s.frames,
               (unsigned long long)s.callbacks, (unsigned long long)s.xruns,
               (unsigned long long)s.midiReceived, (unsigned long long)engine->MidiDropped(),
               (unsigned long long)s.guardEvents, (unsigned long long)s.samplesSanitised,
               (unsigned long long)s.presetSwitches, 100 * s.cpuLoadAvg, 100 * s.cpuLoadMax,
               (unsigned long long)s.recorderOverruns, (unsigned long long)midiErrors,
               recordText.c_str());
  ReportPlayer();
  if (osc) {
    osc->Stop();
    std::fprintf(stderr, "msdsynth: play: %s\n", osc->StatusText().c_str());
  }
}

// The live player's counts, read once the audio thread has stopped.
void LiveSession::Impl::ReportPlayer() const {
  if (livePlayer->EditsInstalled() + livePlayer->EditsRebuiltInPlace() > 0)
    std::fprintf(stderr, "msdsynth: play: edits installed %llu, rebuilt in place %llu\n",
                 (unsigned long long)livePlayer->EditsInstalled(),
                 (unsigned long long)livePlayer->EditsRebuiltInPlace());
  const SceneCounters sc = livePlayer->Counters();
  std::fprintf(stderr,
               "msdsynth: play: msd messages applied %llu, skipped %llu (target gone), "
               "refused %llu (no room reserved); timed commands applied early %llu (no slot)\n",
               (unsigned long long)sc.messagesApplied, (unsigned long long)sc.messagesMissing,
               (unsigned long long)sc.messagesNoRoom, (unsigned long long)sc.timedOverflow);
  for (int r = 0; r < kRefusals; ++r)  // commands refused, by reason
    if (sc.refused[r] > 0)
      std::fprintf(stderr, "msdsynth: play: refused %llu commands: %s\n",
                   (unsigned long long)sc.refused[r], RefusalText(static_cast<Refusal>(r)));
}

// ---- LiveSession ---------------------------------------------------------------------------

LiveSession::LiveSession(const LiveOptions& options, LiveFrontEnd* frontEnd)
    : impl_(std::make_unique<Impl>(options, frontEnd)) {}

LiveSession::~LiveSession() = default;

int LiveSession::Run() {
  impl_->Start();
  impl_->PrintBanner();
  return impl_->Loop();
}

int RunLiveSession(const LiveOptions& options, LiveFrontEnd* frontEnd) {
  InstallStopSignals();
  try {
    LiveSession session(options, frontEnd);
    return session.Run();
  } catch (const HostError& e) {  // ~LiveSession has stopped what ran
    std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
    return 1;
  }
}

}  // namespace msd::host
