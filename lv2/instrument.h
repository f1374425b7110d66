// The LV2 instrument (docs/plugin.md): a host of ScenePlayer beside host/ and render/, driven
// through the plugin's ports. Threads, as the LV2 spec names them:
//  - audio (run, WorkResponse): plays the current scene; never allocates, locks or waits;
//  - worker (Work): loads scenes, prepares edits, frees retired scenes;
//  - instantiation (constructor, Activate, destructor) and state (Save, Restore: the
//    host's thread, concurrent with run; Restore hands its load to the worker).
// The worker, Save, Restore and Activate share the session record under one mutex, which
// run() never takes.
#pragma once

#include <lv2/atom/forge.h>
#include <lv2/core/lv2.h>
#include <lv2/log/logger.h>
#include <lv2/state/state.h>
#include <lv2/worker/worker.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "instruments/play/rt_probe.h"
#include "instruments/play/scene_player.h"
#include "lv2/uris.h"

namespace msd::lv2 {

// Port indices, as in msdsynth.ttl.
enum Port : std::uint32_t {
  kMidiIn = 0,
  kNotify,
  kOutL,
  kOutR,
  kGain,
  kTickScale,
  kMacro1,  // .. kMacro1 + 7
  kPortCount = kMacro1 + 8,
};
inline constexpr int kMacros = 8;
// instrument: out_l, out_r (kOutL, kOutR); instrument-16: out_1 .. out_16 from index 2, and
// the control ports after them, in the order above (msdsynth-16.ttl).
inline constexpr int kMaxOutputs = 16;

// What a scene was loaded from and what was done to it since: the plugin's state.
struct SessionRecord {
  std::string path;                // the scene file or msd script
  std::vector<std::string> edits;  // msd edit messages applied since load, in order
};

// A scene ready to play: built off the audio thread, played by run(), freed on the worker.
struct LoadedScene {
  SessionRecord record;
  std::unique_ptr<ScenePlayer> player;
  double baseTickRate = 0;  // the scene's own, which tick_scale multiplies
};

class Instrument {
 public:
  // Instantiation thread. Throws std::runtime_error (no urid:map, the default scene).
  // `outputs`: 2 (instrument) or kMaxOutputs (instrument-16).
  Instrument(double sampleRate, const std::string& bundlePath, const LV2_Feature* const* features,
             int outputs = 2);
  ~Instrument();
  Instrument(const Instrument&) = delete;
  Instrument& operator=(const Instrument&) = delete;

  void Connect(std::uint32_t port, void* data);
  void Activate();  // the scene back to its load state (edits and macros re-applied)
  void Run(std::uint32_t frames) noexcept;

  LV2_Worker_Status Work(LV2_Worker_Respond_Function respond, LV2_Worker_Respond_Handle handle,
                         std::uint32_t size, const void* data);
  LV2_Worker_Status WorkResponse(std::uint32_t size, const void* data) noexcept;

  LV2_State_Status Save(LV2_State_Store_Function store, LV2_State_Handle handle,
                        const LV2_Feature* const* features);
  LV2_State_Status Restore(LV2_State_Retrieve_Function retrieve, LV2_State_Handle handle,
                           const LV2_Feature* const* features);

  struct Job;                                    // worker requests (lv2/instrument_jobs.h)
  struct Reply;                                  // worker responses
  static constexpr std::size_t kMaxText = 2048;  // a path or an edit message in a job

 private:
  static constexpr int kMaxMidi = 2048;  // MIDI events per run(); the rest is dropped

  // Off the audio thread: a scene loaded from `record.path` with `record.edits` applied, at
  // this instance's rate; the current macros and tick scale applied. Throws on a bad file.
  std::unique_ptr<LoadedScene> Build(const SessionRecord& record) const;
  void ApplyKnobs(LoadedScene& loaded) const;  // set macros and tick scale, off the audio thread
  LoadedScene* Keep(std::unique_ptr<LoadedScene> loaded);  // into owned_ (mutex held)
  void LogError(const std::string& line) const;

  // Audio thread.
  void ReadControls() noexcept;
  void ReadEvents() noexcept;
  void ReadMidi(std::int64_t frames, const std::uint8_t* bytes, std::uint32_t size) noexcept;
  void ReadObject(const LV2_Atom_Object* object) noexcept;  // 8-byte aligned
  void Schedule(std::uint32_t kind, const void* text, std::size_t size) noexcept;
  void NotifyScene() noexcept;
  void Render(std::uint32_t frames) noexcept;
  void CopyOut(int channels, std::uint32_t at, int frames, float step, bool unity) noexcept;

  double sampleRate_;
  std::string bundlePath_;
  int maxBlock_ = 4096;
  LV2_URID_Map* map_ = nullptr;
  LV2_Worker_Schedule* schedule_ = nullptr;
  LV2_Log_Logger logger_{};
  bool hasLog_ = false;
  bool stats_ = false;  // $MSD_LV2_STATS: log run()'s longest time at cleanup
  // The real-time safety tests' probe (instruments/play/rt_probe.h), when one is preloaded.
  const MsdRtProbe* probe_ = FindRtProbe();
  Uris uris_{};
  LV2_Atom_Forge forge_{};
  LV2_Atom_Forge_Frame notifyFrame_{};

  // Ports.
  const LV2_Atom_Sequence* midiIn_ = nullptr;
  LV2_Atom_Sequence* notify_ = nullptr;
  int outputs_ = 2;
  std::array<float*, kMaxOutputs> out_{};  // the first outputs_ are this plugin's
  const float* gain_ = nullptr;
  const float* tickScale_ = nullptr;
  std::array<const float*, kMacros> macro_{};

  // Worker side (mutex_): every scene built and not yet freed, the newest one (edits are
  // prepared on its player), and a restore waiting for the worker.
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<LoadedScene>> owned_;
  LoadedScene* newest_ = nullptr;
  std::unique_ptr<SessionRecord> pendingRestore_;
  std::array<float, kMacros> pendingMacros_{};

  // Audio side.
  LoadedScene* current_ = nullptr;
  std::vector<MidiMessage> midi_;  // this run's events, by frame
  int midiCount_ = 0;
  std::vector<float> scratch_;
  std::array<std::array<std::uint8_t, 128>, 16> held_{};  // velocity of each held note
  bool replayHeld_ = false;  // a new scene: the held notes sound in it from frame 0
  alignas(8) std::uint8_t atomCopy_[kMaxText + 256 + sizeof(LV2_Atom)];  // ReadEvents' object
  bool notifyScene_ = false;                // a new scene: tell the host on notify
  std::array<float, kMacros> macroSeen_{};  // the port values last seen (defaults: 0)
  float tickScaleSeen_ = 1.0f;
  float gainNow_ = 1.0f;  // linear, ramped per block
  std::uint64_t midiDropped_ = 0, jobsDropped_ = 0;
  std::int64_t runNsMax_ = 0;
  std::uint64_t runs_ = 0, frames_ = 0, swaps_ = 0;

  // Written by the audio thread (and by a restore's swap), read by Save and Build: the macro
  // values set so far (NaN: never set) and the tick scale.
  std::array<std::atomic<float>, kMacros> macroValue_;
  std::atomic<float> tickScaleValue_{1.0f};
};

}  // namespace msd::lv2
