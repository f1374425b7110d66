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
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>

#include "host/audio_engine.h"
#include "host/audio_stream.h"
#include "host/headless_stream.h"
#include "host/midi_input.h"
#include "host/osc_receiver.h"
#include "host/osc_request.h"
#include "host/osc_sender.h"
#include "host/osc_stream.h"
#include "host/osc_timed_pool.h"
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

 public:
  bool Eof() const { return eof_; }
};

// Waits up to timeoutMs for stdin (unless it ended) or the OSC socket to be readable.
void WaitForInput(bool stdinOpen, int oscFd, int timeoutMs) {
  pollfd p[2];
  int n = 0;
  if (stdinOpen) p[n++] = {0, POLLIN, 0};
  if (oscFd >= 0) p[n++] = {oscFd, POLLIN, 0};
  poll(p, static_cast<nfds_t>(n), timeoutMs);
}

// The OSC side of a session: the input socket, the stream ring and the sender thread.
struct OscSide {
  std::unique_ptr<OscReceiver> receiver;
  std::unique_ptr<OscStream> stream;
  std::unique_ptr<OscSender> sender;
  std::unique_ptr<OscTimedPool> pool;  // future bundles' messages
  std::uint64_t accepted = 0, refused = 0;
};

// How long before its time a timed msd message leaves the pool, beyond two blocks: room for
// this loop's wake-up, so that the audio thread has it before the block of its sample.
constexpr std::int64_t kOscPoolLeadNs = 30'000'000;
constexpr int kOscPoolSlots = 1024;

std::string OscStatus(const OscSide& osc) {
  const OscStreamCounters c = osc.stream->Counters();
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "osc in %llu accepted %llu refused (%llu datagrams); out %llu bundles, %llu frames dropped, "
      "%llu truncated; timed %llu held %llu overflow; clock anchored %llu",
      (unsigned long long)osc.accepted, (unsigned long long)osc.refused,
      (unsigned long long)osc.receiver->Datagrams(), (unsigned long long)osc.sender->BundlesSent(),
      (unsigned long long)(c.framesDropped + c.queriesDropped),
      (unsigned long long)c.framesTruncated, (unsigned long long)osc.pool->HeldTotal(),
      (unsigned long long)osc.pool->Overflow(),
      (unsigned long long)osc.stream->Clock().Reanchors());
  return buf;
}

void SendOscError(const OscSender& sender, const OscReply& from, const std::string& text) {
  const bool out = !sender.OutHost().empty();
  SendOscErrorTo(out ? sender.OutHost().c_str() : from.host,
                 out ? sender.OutPort().c_str() : from.port, text);
}

}  // namespace

int RunLiveSession(const LiveOptions& o, LiveFrontEnd* frontEnd) {
  InstallStopSignals();
  const bool tty = isatty(2) && !o.quiet;
  auto scene = LoadScene(o.preset);
  if (o.tick == "external") {  // the scene's model, clocked by `bang` (terminal, OSC)
    SceneDef def = scene->Def();
    // An audio-rate model ticks every sample (its one clock); before issue 25 the flag was
    // taken and ignored there, and `bang` did nothing.
    if (def.clock.Audio())
      throw std::runtime_error("--tick external: " + o.preset +
                               " ticks at the audio rate (tick_rate = \"audio\"): a tick every "
                               "sample, never on bang");
    def.clock.kind = Clock::Kind::kExternal;  // ticks_every's N is kept, as before
    scene = std::make_shared<const Scene>(std::move(def));
  }

  AudioStreamOptions ao;
  ao.api = o.audioApi;
  ao.device = o.device;
  ao.sampleRate = o.rate;
  ao.bufferFrames = o.buffer;
  ao.clientName = o.clientName;
  // Two outputs as always (a mono scene on both); a wider scene opens one a channel (JACK:
  // out_1 ... out_N, host/jack_stream.h).
  ao.channels = std::max(2, scene->Def().channels);
  const bool headless = o.audioApi == "none";
  std::unique_ptr<AudioStream> stream;
  std::unique_ptr<HeadlessStream> timer;  // --audio-api none
  OscSide osc;
  try {
    if (headless)
      timer = std::make_unique<HeadlessStream>(o.rate > 0 ? o.rate : 48000, o.buffer, ao.channels);
    else
      stream = std::make_unique<AudioStream>(ao);
    if (o.oscIn > 0) osc.receiver = std::make_unique<OscReceiver>(o.oscBind, o.oscIn);
  } catch (const HostError& e) {
    std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
    return 1;
  }
  const int rate = headless ? timer->SampleRate() : stream->SampleRate();
  const int bufferFrames = headless ? timer->BufferFrames() : stream->BufferFrames();
  if (rate < 22050 || rate > 192000) {  // the voices' range (synth/sample_rate.h)
    std::fprintf(stderr,
                 "msdsynth: play: the device runs at %d Hz; msdsynth plays at 22050 to 192000 Hz\n",
                 rate);
    return 1;
  }
  EngineConfig config;
  config.sampleRate = rate;
  config.maxBlockFrames = std::max(4096, bufferFrames);
  config.outputChannels = ao.channels;
  config.crossfadeFrames = rate / 100;
  // The window's snapshots: room for large scenes, fixed before the audio thread starts.
  std::unique_ptr<SnapshotFeed> feed;
  if (frontEnd) feed = std::make_unique<SnapshotFeed>(4096, 8192, kMaxDims);
  if (osc.receiver) {
    // Room for large scenes: 64 frames of 8192 answers, fixed before the audio thread starts.
    const int dims = std::max(1, scene->Def().dims);
    // What the stream holds: the scene's [osc]/[[osc]] entries, or massesPos of every mass.
    std::vector<OscSelection> entries;
    std::vector<std::string> addresses;
    for (const OscEntryDef& e : scene->Def().osc) {
      OscSelection sel;
      sel.entry = static_cast<std::int16_t>(addresses.size());
      addresses.push_back(e.address);
      sel.descriptor = e.descriptor;
      sel.source = e.source;
      sel.selector = e.selector;
      // Named as msd names `get SEL`'s answers: every element SEL (by name, the L form, SELName);
      // a selection of creation numbers SELNo (by name SELId).
      sel.form = e.byName ? MsdGetForm::kName : MsdGetForm::kEach;
      if (e.ids.empty()) {
        entries.push_back(sel);
        continue;
      }
      sel.form = e.byName ? MsdGetForm::kId : MsdGetForm::kNo;
      for (int id : e.ids) {
        sel.target = {MsdTarget::Kind::kId, id, -1, 0};
        entries.push_back(sel);
      }
    }
    if (entries.empty()) entries.push_back(OscSelection{});
    const int every = o.oscEvery > 0 ? o.oscEvery : scene->Def().oscEvery;  // the flag wins
    osc.stream = std::make_unique<OscStream>(64, 8192, 8192 * dims, std::move(entries), every,
                                             std::move(addresses));
    osc.pool = std::make_unique<OscTimedPool>(kOscPoolSlots);
    try {
      osc.sender = std::make_unique<OscSender>(*osc.stream, o.oscOut);
    } catch (const HostError& e) {
      std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
      return 1;
    }
  }
  auto makePlayer = [&](std::shared_ptr<const Scene> s) {
    const std::string file = s->Def().file;
    auto p = std::make_unique<ScenePlayer>(std::move(s), rate, config.maxBlockFrames);
    if (!o.demo) p->SkipGestures();  // silent until played (docs/play.md)
    for (const auto& w : p->Warnings())
      std::fprintf(stderr, "%s: warning: %s\n", file.c_str(), w.c_str());
    // Real-time safe (snapshot_feed.h, osc_stream.h).
    std::function<void(const ScenePlayer&)> window = feed ? feed->Observer() : nullptr;
    OscStream* stream = osc.stream.get();
    // Called only on the ticks either wants (the audio rate keeps its batch path between).
    std::int64_t every = 0;
    if (window) every = SnapshotFeed::EveryTicks(p->TickRate());
    if (stream && stream->Every() > 0) every = std::gcd(every, std::int64_t{stream->Every()});
    if (window || stream)
      p->SetTickObserver(
          [window, stream](const ScenePlayer& player) {
            if (window) window(player);
            if (stream) stream->OnTick(player);
          },
          std::max<std::int64_t>(every, 1));
    if (stream) stream->SetActive(p.get());
    return p;
  };
  auto firstPlayer = makePlayer(scene);
  ScenePlayer* livePlayer = firstPlayer.get();  // the player edits are prepared on
  // What a tick of this model costs here, so that a live clock it cannot afford is refused.
  TickBudget budget = TickBudget::Of(*firstPlayer, MeasureTickCost(scene, rate));
  // A scene whose ticks alone pass the budget plays, with a word at load (H17).
  auto warnCost = [&](const TickBudget& cost, const std::string& file) {
    if (const double load = cost.LoadAt(0); load > kTickBudget)
      std::fprintf(stderr,
                   "%s: warning: its ticks take about %.0f %% of the audio thread (at most %.0f "
                   "%%): expect dropouts; lower the tick rate or the model's size\n",
                   file.c_str(), 100 * load, 100 * kTickBudget);
  };
  warnCost(budget, scene->Def().file);
  if (feed) feed->SetActive(firstPlayer.get());
  if (frontEnd) frontEnd->Describe(*firstPlayer, scene, o.preset);  // before it goes live
  AudioEngine engine(config, std::move(firstPlayer));
  // Every door's commands and edits go through one gate (instruments/edit/command_gate.h): the
  // tick budget's checks, then the queue (at once, or stamped for a sample); a refused edit is
  // taken back from the player's copy.
  CommandGate gate(
      *livePlayer,
      [&engine](const SceneCommand& c, std::int64_t atSample) {
        return atSample >= 0 ? engine.PostCommandAt(c, atSample) : engine.PostCommand(c);
      },
      std::move(budget));
  std::unique_ptr<Recorder> recorder;
  if (!o.record.empty()) {
    recorder = std::make_unique<Recorder>(o.record, rate, config.outputChannels);
    engine.AttachRecorder(recorder.get());
  }
  if (o.seconds > 0)
    engine.SetFrameLimit(static_cast<std::uint64_t>(std::llround(o.seconds * rate)));
  auto& terminalMidi = engine.AddMidiSource();  // `note`/`off` typed at the terminal
  auto& oscMidi = engine.AddMidiSource();       // /note
  if (osc.stream) engine.SetBlockHook(osc.stream.get());

  MidiInputOptions mo;
  mo.api = !o.midiApi.empty() ? o.midiApi : (o.audioApi == "jack" ? "jack" : "alsa");
  mo.select = o.midiIn;
  mo.clientName = mo.api == "jack" ? o.clientName + "-midi" : o.clientName;
  std::unique_ptr<MidiInputs> midi;
  // Every exit from here stops the stream first (no more callbacks into the engine, which the
  // stream outlives), then the MIDI inputs; the recorder, declared after the engine, finalises
  // its file as it goes. The normal exit stops them itself first, to count and report.
  struct StopOnExit {
    std::unique_ptr<AudioStream>& stream;
    std::unique_ptr<HeadlessStream>& timer;
    std::unique_ptr<MidiInputs>& midi;
    ~StopOnExit() {
      if (stream) stream->Stop();
      if (timer) timer->Stop();
      midi.reset();
    }
  } stopOnExit{stream, timer, midi};
  std::string stopReason;
  int exitCode = 0;
  try {
    if (!headless) midi = std::make_unique<MidiInputs>(mo, engine);
    if (headless)
      timer->Start(engine);
    else
      stream->Start(engine);
  } catch (const HostError& e) {
    std::fprintf(stderr, "msdsynth: play: %s\n", e.what());
    return 1;  // StopOnExit, then ~Recorder
  }
  LiveFrontEnd* window = nullptr;  // open once the stream runs
  if (frontEnd) {
    try {
      frontEnd->Open(engine, *feed, gate);
      window = frontEnd;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "msdsynth: play: --gui: %s\n", e.what());
      return 1;  // StopOnExit, then ~Recorder
    }
  }
  std::fprintf(stderr, "msdsynth: play: %s on %s, %d Hz, %d frames", o.preset.c_str(),
               o.audioApi.c_str(), rate, bufferFrames);
  if (midi)
    for (const auto& d : midi->Describe()) std::fprintf(stderr, "; MIDI %s", d.c_str());
  if (osc.receiver)
    std::fprintf(stderr, "; OSC in %s:%d%s%s", o.oscBind.c_str(), o.oscIn,
                 o.oscOut.empty() ? "" : ", out ", o.oscOut.c_str());
  std::fprintf(stderr, "\n");
  if (!o.quiet) std::fprintf(stderr, "%s\n", SceneBanner(scene->Def()).c_str());
  // With a keyboard on stdin the status line is not drawn over in place (typed text would run
  // into it): `status` prints it.
  const bool statusInPlace = tty && !isatty(STDIN_FILENO);

  const auto start = std::chrono::steady_clock::now();
  auto lastStatus = start;
  auto lastProgress = start;
  std::uint64_t lastCallbacks = 0;
  bool clampWarned = false;  // the polyphony clamp warning, written once
  LineReader stdinLines;
  std::unique_ptr<ScenePlayer> pendingPlayer;
  std::optional<TickBudget> nextBudget;  // the pending player's, for the gate at its handover
  auto switchPreset = [&](const std::string& name) {
    // Built here, off the audio thread; handed over at the top of the next loop.
    auto next = LoadScene(name);
    pendingPlayer = makePlayer(next);
    nextBudget = TickBudget::Of(*pendingPlayer, MeasureTickCost(next, rate));
    warnCost(*nextBudget, next->Def().file);
    if (window) {
      feed->SetActive(pendingPlayer.get());
      window->Describe(*pendingPlayer, next, name);
    }
    std::fprintf(stderr, "%smsdsynth: play: preset %s\n", tty ? "\n" : "", name.c_str());
  };
  // One OSC message: parsed, resolved on the player's copy and posted, all on this thread (the
  // one producer of the command queue and of the edits). `dueNs` >= 0: a timed bundle's
  // message whose time has come (or nearly): msd messages and scene commands are stamped with
  // the sample its time names (the audio thread applies them on the first tick at or after
  // it), a note carries that time as its arrival.
  auto applyOsc = [&](const OscIncoming& in, std::int64_t dueNs) {
    try {
      OscRequest r = ParseOscRequest(in.path, in.args, livePlayer->Dims());
      const char* full = nullptr;  // a queue that had no room
      const bool timed = dueNs >= 0 && osc.stream->Clock().Anchored();
      const std::int64_t atSample = timed ? osc.stream->Clock().SampleAt(dueNs) : -1;
      using K = OscRequest::Kind;
      if (r.kind == K::kMsd) {
        if ((r.msd.verb == MsdVerb::kRestore || r.msd.verb == MsdVerb::kClear) && dueNs < 0)
          osc.pool->Clear();  // and what it held
        if (const std::string why = gate.Message(r.msd, atSample); why == CommandGate::kQueueFull) {
          full = "command queue";
        } else if (!why.empty()) {
          ++osc.refused;
          SendOscError(*osc.sender, in.from, std::string(in.path) + ": " + why);
          return;
        }
      } else if (r.kind == K::kScene) {
        if (const std::string why = gate.Scene(r.scene, atSample); !why.empty()) {
          ++osc.refused;
          SendOscError(*osc.sender, in.from, std::string(in.path) + ": " + why);
          return;
        }
      } else if (r.kind == K::kNote) {
        HostMidiEvent e;
        e.arrivalNs = dueNs >= 0 ? dueNs : SteadyNowNs();
        e.status = r.velocity > 0 ? 0x90 : 0x80;
        e.data1 = static_cast<std::uint8_t>(r.note);
        e.data2 = static_cast<std::uint8_t>(r.velocity);
        if (!oscMidi.TryPush(e)) full = "MIDI queue";
      } else if (r.kind == K::kPreset) {
        switchPreset(r.preset);
      } else if (r.kind == K::kGet) {
        OscQuery q;
        for (const MsdOp& op : livePlayer->ResolveAnswers(r.msd)) {  // throws for a name not held
          OscSelection& w = q.what[static_cast<std::size_t>(q.count++)];
          w.verb = op.verb;
          w.selector = op.selector;
          w.form = op.form;
          w.axis = static_cast<std::int8_t>(op.axis);
          w.target = op.target;
        }
        q.reply = in.from;
        if (!osc.stream->PostQuery(q)) full = "query queue";
      }
      if (full == nullptr) {
        ++osc.accepted;
      } else {
        ++osc.refused;
        SendOscError(*osc.sender, in.from, std::string(in.path) + ": " + full + " full");
      }
    } catch (const std::exception& e) {
      ++osc.refused;
      SendOscError(*osc.sender, in.from, e.what());
    }
  };
  // A message as it arrives: at once, or held in the pool when its bundle's time lies ahead
  // (checked now, so a bad message is answered now; resolved when it leaves the pool).
  const std::int64_t leadNs = static_cast<std::int64_t>(2e9 * bufferFrames / rate) + kOscPoolLeadNs;
  auto handleOsc = [&](const OscIncoming& in) {
    if (in.timetag <= OscClock::kImmediately) return applyOsc(in, -1);
    const std::int64_t dueNs = osc.stream->Clock().SteadyNsOf(in.timetag);
    if (dueNs <= SteadyNowNs()) return applyOsc(in, dueNs);  // late: at once
    try {
      const OscRequest r = ParseOscRequest(in.path, in.args, livePlayer->Dims());
      const bool exact = r.kind == OscRequest::Kind::kMsd || r.kind == OscRequest::Kind::kScene;
      const auto held = osc.pool->Hold(in, dueNs, exact ? dueNs - leadNs : dueNs, SteadyNowNs());
      if (held != OscTimedPool::HoldResult::kHeld) {
        ++osc.refused;
        SendOscError(*osc.sender, in.from, std::string(in.path) + ": " + osc.pool->Refusal(held));
      }
    } catch (const std::exception& e) {
      ++osc.refused;
      SendOscError(*osc.sender, in.from, e.what());
    }
  };
  auto badOsc = [&](const OscReply& from, const std::string& why) {
    ++osc.refused;
    SendOscError(*osc.sender, from, why);
  };
  while (stopReason.empty()) {
    if (StopRequested())
      stopReason = StopSignal() == SIGTERM ? "SIGTERM" : "SIGINT";
    else if (engine.Finished())
      stopReason = "end of --seconds";
    else if (AudioStream::Failed() || (stream ? !stream->Running() : !timer->Running())) {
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
    if (const EngineStatus st = engine.ReadStatus(); st.notesClamped > 0 && !clampWarned) {
      // [scene] polyphony: the audio thread counts; the warning is written here, once.
      clampWarned = true;
      std::fprintf(stderr,
                   "%smsdsynth: play: polyphony: note %d is above the playable range: clamped "
                   "to note %d\n",
                   tty ? "\n" : "", st.firstClampedNote, st.clampedToNote);
    }
    if (!stopReason.empty()) break;
    engine.CollectRetired();
    livePlayer->CollectEdits();
    ScenePlayer* const next = pendingPlayer.get();
    if (pendingPlayer && engine.PostPlayer(pendingPlayer)) {
      pendingPlayer.reset();
      livePlayer = next;  // the retired one is freed only by CollectRetired, on this thread
      gate.SetPlayer(*livePlayer, std::move(nextBudget));
    }
    if (window && !window->Frame(engine.ReadStatus())) stopReason = "window closed";
    if (osc.receiver) {
      int waitMs = window ? 0 : 20;
      const std::int64_t next = osc.pool->NextReleaseNs();
      if (next != OscTimedPool::kEmpty)
        waitMs =
            static_cast<int>(std::clamp<std::int64_t>((next - SteadyNowNs()) / 1000000, 0, waitMs));
      WaitForInput(!stdinLines.Eof(), osc.receiver->Fd(), waitMs);
      osc.receiver->Drain(handleOsc, badOsc);
      osc.pool->Release(SteadyNowNs(), applyOsc);
    }
    if (auto line = stdinLines.Poll(window || osc.receiver ? 0 : 20)) {
      try {
        const TerminalCommand c = ParseTerminalCommand(*line);
        using K = TerminalCommand::Kind;
        std::string why;  // empty: done, and c.text answers
        if (c.kind == K::kScene) {
          why = gate.Scene(c.scene);
        } else if (c.kind == K::kNoteOn || c.kind == K::kNoteOff) {
          HostMidiEvent e;
          e.arrivalNs = SteadyNowNs();
          e.status = c.kind == K::kNoteOn ? 0x90 : 0x80;
          e.data1 = c.note;
          e.data2 = c.kind == K::kNoteOn ? c.velocity : 0;
          terminalMidi.TryPush(e);
        } else if (c.kind == K::kPreset) {
          switchPreset(c.preset);
        } else if (c.kind == K::kEdit) {
          // Resolved and compiled here, on the player's copy of the model; the callback only
          // runs the ops and swaps the plan in (ScenePlayer::PrepareEdit).
          why = gate.Edit(c.edit);
        } else if (c.kind == K::kStatus) {
          std::fprintf(stderr, "%s\n",
                       StatusLine(engine.ReadStatus(), engine.MidiDropped()).c_str());
          if (osc.receiver) std::fprintf(stderr, "%s\n", OscStatus(osc).c_str());
        } else if (c.kind == K::kQuit) {
          stopReason = "quit";
        }
        const std::string& answer = why.empty() ? c.text : why;  // every command answers
        if (!answer.empty())
          std::fprintf(stderr, "%s%s\n", statusInPlace ? "\n" : "", answer.c_str());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s%s\n", tty ? "\n" : "", e.what());
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (statusInPlace && now - lastStatus > std::chrono::milliseconds(250)) {
      lastStatus = now;
      std::fprintf(stderr, "\r%s%s ", StatusLine(engine.ReadStatus(), engine.MidiDropped()).c_str(),
                   osc.receiver ? ("  " + OscStatus(osc)).c_str() : "");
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
  if (stream) stream->Stop();
  if (timer) timer->Stop();
  const std::uint64_t midiErrors = midi ? midi->Errors() : 0;  // RtMidi's own errors and overflows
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
               "refused %llu (no room reserved); timed commands applied early %llu (no slot)\n",
               (unsigned long long)sc.messagesApplied, (unsigned long long)sc.messagesMissing,
               (unsigned long long)sc.messagesNoRoom, (unsigned long long)sc.timedOverflow);
  for (int r = 0; r < kRefusals; ++r)  // commands refused, by reason
    if (sc.refused[r] > 0)
      std::fprintf(stderr, "msdsynth: play: refused %llu commands: %s\n",
                   (unsigned long long)sc.refused[r], RefusalText(static_cast<Refusal>(r)));
  if (osc.receiver) {
    osc.sender->Stop();
    std::fprintf(stderr, "msdsynth: play: %s\n", OscStatus(osc).c_str());
  }
  return exitCode;
}

}  // namespace msd::host
