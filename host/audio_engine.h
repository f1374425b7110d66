// The audio callback of the live host, free of any audio API so that tests and the benchmark
// call it offline: MIDI from SPSC queues, commands and preset hand-over from the control thread,
// the ScenePlayer, output sanitising, the recorder, CPU load and xrun counts.
//
// Threads: one audio thread calls Process(). One control thread (the terminal loop) calls
// Post*() and CollectRetired(). Each MIDI input thread owns the producer side of one source
// queue. Any thread reads the status through ReadStatus() — but only one reader at a time.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "host/host_midi.h"
#include "host/recorder.h"
#include "host/spsc_queue.h"
#include "host/triple_buffer.h"
#include "instruments/play/rt_probe.h"
#include "instruments/play/scene_player.h"

namespace msd::host {

struct EngineConfig {
  double sampleRate = 48000;
  int maxBlockFrames = 4096;  // the largest block Process() accepts
  int outputChannels = 2;     // the device's; a mono scene is copied to every channel
  int crossfadeFrames = 480;  // preset hand-over: 10 ms at 48 kHz, old out while new comes in
  std::size_t midiQueueCapacity = 4096;  // per source: a burst of many blocks' worth
  int maxMidiPerBlock = 1024;            // the rest waits in the queue for the next block
};

// What the display shows; written by the audio thread once per block.
struct EngineStatus {
  double cpuLoad = 0;     // last block: time in the callback / block duration
  double cpuLoadAvg = 0;  // exponential average over ~1 s
  double cpuLoadMax = 0;  // since start
  std::uint64_t callbacks = 0;
  std::uint64_t frames = 0;            // frames produced
  std::uint64_t xruns = 0;             // blocks the audio API flagged as late
  std::uint64_t midiReceived = 0;      // MIDI events that reached the scene
  std::uint64_t guardEvents = 0;       // masses the scene's stability guard reset (current scene
                                       // plus all earlier ones)
  std::uint64_t samplesSanitised = 0;  // NaN/Inf replaced by 0 (scene and host)
  std::uint64_t messagesSkipped = 0;   // msd messages whose target was gone or found no room
  std::uint64_t presetSwitches = 0;
  std::uint64_t recorderOverruns = 0;  // blocks the recorder's ring had no room for
  std::uint64_t framesRecorded = 0;    // frames pushed to the recorder
  bool finished = false;               // the --seconds limit was reached
  // [scene] polyphony, the current scene's: notes above the playable range clamped to it
  // (the first of them and the note it sounds as; -1: none). The control thread warns once.
  std::uint64_t notesClamped = 0;
  int firstClampedNote = -1, clampedToNote = -1;
};

// A request from the control thread to the audio thread.
struct HostCommand {
  enum class Kind : std::uint8_t { kScene, kSwapPlayer };
  Kind kind = Kind::kScene;
  SceneCommand scene;
  ScenePlayer* player = nullptr;  // kSwapPlayer: ownership passes to the audio thread
  std::int64_t atSample = -1;     // kScene: >= 0, ScenePlayer::ApplyAt that sample
};

// Called by the audio thread after each block with the scene now playing (the OSC stream
// answers queries there). Must be real-time safe: no allocation, lock, wait or I/O.
class BlockHook {
 public:
  virtual ~BlockHook() = default;
  virtual void AfterBlock(const ScenePlayer& player) noexcept = 0;
  // After the block's commands, before its samples: the callback entered at `nowNs` (SteadyNowNs)
  // renders `frames` from the player's SampleClock() on. Real-time safe too.
  virtual void BeforeBlock(const ScenePlayer& player, std::int64_t nowNs, int frames) noexcept {
    (void)player, (void)nowNs, (void)frames;
  }
};

// How the control side posts a scene command to the audio thread (with whatever checks the
// session makes first); false when it was refused or the queue was full. Main thread.
using CommandPost = std::function<bool(const SceneCommand&)>;

class AudioEngine {
 public:
  static constexpr int kMaxMidiSources = 16;

  // Control thread. Allocates every buffer the callback will use.
  AudioEngine(const EngineConfig& config, std::unique_ptr<ScenePlayer> player);
  // Control thread, after the audio thread stopped: frees the players.
  ~AudioEngine();
  AudioEngine(const AudioEngine&) = delete;
  AudioEngine& operator=(const AudioEngine&) = delete;

  // Control thread, before the audio thread starts. A queue for one MIDI producer thread;
  // owned by the engine. Throws when kMaxMidiSources are taken.
  SpscQueue<HostMidiEvent>& AddMidiSource();
  // Control thread, before start. The recorder is fed every block (until the frame limit).
  void AttachRecorder(Recorder* recorder) { recorder_ = recorder; }
  // Control thread, before start. After this many frames the engine records no more, outputs
  // silence and reports finished (0: no limit).
  void SetFrameLimit(std::uint64_t frames) { frameLimit_ = frames; }
  // Control thread, before start. Overrides the probe found with FindRtProbe().
  void SetRtProbe(const MsdRtProbe* probe) { probe_ = probe; }
  // Control thread, before start.
  void SetBlockHook(BlockHook* hook) { hook_ = hook; }

  // Control thread only. Wait-free; false when the command queue is full.
  bool PostCommand(const SceneCommand& command);
  // The same, applied on the first tick at or after sample `atSample` of the player then
  // playing (ScenePlayer::ApplyAt): timed OSC bundles.
  bool PostCommandAt(const SceneCommand& command, std::int64_t atSample);
  // Control thread only. Hands a new scene to the audio thread, which crossfades to it. False
  // (and the player is given back, through `player`) when the queue is full or too many old
  // players wait to be freed: call CollectRetired() and try again.
  bool PostPlayer(std::unique_ptr<ScenePlayer>& player);
  // Control thread only. Frees the players the audio thread has finished with; returns how many.
  int CollectRetired();

  // Audio thread only: the callback. Never allocates, locks, waits or does I/O. `out` holds
  // frames*outputChannels interleaved floats. `nowNs` is SteadyNowNs() at the callback's entry;
  // `xrun` is the audio API's under/overflow flag for this block.
  void Process(float* out, int frames, std::int64_t nowNs, bool xrun) noexcept;

  // One reader thread at a time (the display, or the control thread after the stream stopped).
  EngineStatus ReadStatus() { return status_.Read(); }
  // Any thread.
  bool Finished() const { return finished_.load(std::memory_order_acquire); }
  // Any thread: MIDI events dropped because a source queue was full.
  std::uint64_t MidiDropped() const;
  // Any thread.
  const EngineConfig& Config() const { return config_; }

  // Where an event that arrived at arrivalNs goes in the block of a callback entered at
  // callbackNs: events are placed one block late, at the offset where they arrived within the
  // previous block's duration (a constant latency of one block instead of a jitter of one
  // block). Earlier events go to 0, later ones to frames-1.
  static int FrameOffset(std::int64_t arrivalNs, std::int64_t callbackNs, int frames,
                         double sampleRate);

 private:
  void TakeCommands();
  int GatherMidi(int frames, std::int64_t nowNs);
  void RenderScenes(float* out, int frames);
  void RenderInto(ScenePlayer& player, std::span<const MidiMessage> midi, float* out, int frames);
  void Retire(ScenePlayer* player);

  EngineConfig config_;
  const MsdRtProbe* probe_ = nullptr;
  Recorder* recorder_ = nullptr;
  BlockHook* hook_ = nullptr;
  std::uint64_t frameLimit_ = 0;

  std::array<std::unique_ptr<SpscQueue<HostMidiEvent>>, kMaxMidiSources> midiSources_;
  int midiSourceCount_ = 0;
  SpscQueue<HostCommand> commands_{256};
  SpscQueue<ScenePlayer*> retired_{16};  // audio -> control
  int playersInFlight_ = 0;              // control thread: posted and not yet collected

  // Audio thread state.
  ScenePlayer* current_ = nullptr;
  ScenePlayer* fadingOut_ = nullptr;
  int fadePos_ = 0;
  std::vector<HostMidiEvent> pending_;  // capacity maxMidiPerBlock, gathered per block
  std::vector<MidiMessage> midi_;       // the same, as sample offsets
  std::vector<float> scratch_;          // one player's interleaved output
  std::vector<float> scratchFade_;
  std::int64_t lastCallbackNs_ = 0;
  std::uint64_t retiredGuardEvents_ = 0, retiredSanitised_ = 0;
  std::uint64_t hostSanitised_ = 0;
  EngineStatus running_;
  TripleBuffer<EngineStatus> status_;
  std::atomic<bool> finished_{false};
};

}  // namespace msd::host
