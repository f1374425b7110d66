// A running scene: the model ticking at its control rate inside the audio callback, the
// mapping from model attributes to voice parameters, and the voices (DESIGN.md).
// The live host and `msdsynth render` both drive a scene through Process(), one code path.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "instruments/scene_snapshot.h"

namespace msd {

// A MIDI channel message at a sample offset inside the block being processed.
struct MidiMessage {
  std::uint32_t frame = 0;  // 0 .. frames-1 of the current Process() call
  std::uint8_t status = 0, data1 = 0, data2 = 0;
};

struct SceneEdit;  // instruments/scene_edit.h

// A parameter change from another thread (terminal, GUI): plain, copied through an SPSC queue.
struct SceneCommand {
  enum class Kind : std::uint8_t {
    kControlChange,
    kSetTonic,
    kGrab,
    kMoveGrab,
    kRelease,
    kThrow,          // release with `speed`: the next tick moves the mass by speed/tickRate
    kSetLinkGroup,   // LinkGroups()[mass]: parameter `cc` (a CcParam) := value, model units
    kEdit,           // install `edit`, prepared by PrepareEdit
    kSetTickRate,    // `value` Hz from the next tick (clamped to 1 Hz .. the sample rate)
    kSetIntegrator,  // `mass` an IntegratorKind, `cc` substeps (1..64); refused for models
                     // too large to keep every integrator's scratch (CanSwitchIntegrator)
  };
  Kind kind = Kind::kControlChange;
  std::uint8_t cc = 0;              // kControlChange: behaves as that MIDI CC
  float value = 0;                  // CC value 0..127, or tonic (MIDI note)
  float point[3] = {0, 0, 0};       // kGrab / kMoveGrab / kThrow, on the model axes `axes`
  int mass = -1;                    // kGrab: this mass (creation number), not the nearest to point
  std::int8_t axes[3] = {0, 1, 2};  // the model axis of each point[] (-1: unused); other
                                    // axes keep where the held mass was
  float speed[3] = {0, 0, 0};       // kThrow: model units per second, on `axes`
  SceneEdit* edit = nullptr;        // kEdit: owned by the player from here on
};

// Links that share a name, for the GUI's sliders; values as loaded, in model units.
struct LinkGroup {
  std::string name;
  std::vector<int> links;  // creation numbers
  double stiffness = 0, damping = 0, restLength = 0;
  bool hasRestLength = false;  // false: each link's L0 is its length at creation
};

struct SceneCounters {
  std::uint64_t ticks = 0;
  std::uint64_t guardEvents = 0;       // masses reset by the model's guard
  std::uint64_t samplesSanitised = 0;  // NaN/Inf replaced by 0 at the output
  std::uint64_t midiEvents = 0;
  std::uint64_t commandsRefused = 0;  // kSetIntegrator out of range or not switchable
};

class Scene;  // the loaded definition (scene file or msd script)

class ScenePlayer {
 public:
  // Builds everything (allocates); off the audio thread. Throws std::runtime_error.
  ScenePlayer(std::shared_ptr<const Scene> scene, double sampleRate, int maxBlockFrames);
  ~ScenePlayer();
  ScenePlayer(const ScenePlayer&) = delete;
  ScenePlayer& operator=(const ScenePlayer&) = delete;

  int Channels() const;  // 1 or 2
  double SampleRate() const;
  // Audio thread only: no allocation, lock, wait or I/O. `out` holds frames*Channels()
  // interleaved floats; `midi` is sorted by frame. Ticks span block edges exactly.
  void Process(std::span<const MidiMessage> midi, std::span<float> out, int frames);
  void Apply(const SceneCommand& command);  // audio thread only
  SceneCounters Counters() const;           // audio thread, or after it stopped

  // Structural edits while playing (issue 6; instruments/scene_edit.h). Control thread, one
  // thread at a time: resolves an msd message (setLMin, setLMax, setD2, setPow, setFixed,
  // setMobile, deleteMass, deleteLink) on the player's own copy of the model, applies it
  // there and compiles the tick plan; send the result in a SceneCommand{kEdit}. Throws
  // ScriptError for a bad message, or when kMaxEditsInFlight edits wait to be collected.
  static constexpr int kMaxEditsInFlight = 16;
  SceneEdit* PrepareEdit(const std::string& message);
  // Control thread: frees the edits the audio thread is done with; returns how many.
  int CollectEdits();
  // Edits installed with their off-thread plan, and those whose plan did not fit the live
  // structure (then the tick rebuilt it in place). Audio thread, or after it stopped.
  std::uint64_t EditsInstalled() const;
  std::uint64_t EditsRebuiltInPlace() const;

  // Load-time warnings (stability of the scheme), one line each. Any thread, after construction.
  const std::vector<std::string>& Warnings() const;
  // Model attributes by creation number, for traces and display: what = 0 position,
  // 1 speed, 2 force. Audio thread, or from the thread that calls Process offline.
  double MassValue(int massId, int axis, int what) const;
  int Dims() const;
  double TickRate() const;  // Hz, as it is now (kSetTickRate changes it)
  IntegratorKind Integrator() const;
  int Substeps() const;
  // Whether kSetIntegrator can switch this scene's model on the audio thread (models up to
  // 65,536 position values keep every integrator's scratch). Any thread, after construction.
  bool CanSwitchIntegrator() const;
  // Display (instruments/scene_snapshot.h). MakeSnapshot allocates one with room for this
  // scene (any thread but the audio one); Snapshot fills it within its capacity without
  // allocating (audio thread, or the thread that calls Process offline).
  SceneSnapshot MakeSnapshot() const;
  void Snapshot(SceneSnapshot& out) const;
  // Link groups by name, as loaded (any thread, after construction).
  const std::vector<LinkGroup>& LinkGroups() const;
  // Called after every tick, on the thread that calls Process (offline traces; keep it
  // null on the live audio thread unless it is real-time safe).
  void SetTickObserver(std::function<void(const ScenePlayer&)> observer);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Loads a bundled preset by name ("additive", "granular", "scale13") or a scene file path
// (*.toml) or an msd script (*.msd). Throws std::runtime_error with "FILE:LINE: FIELD: ...".
std::shared_ptr<const Scene> LoadScene(const std::string& presetOrPath);

}  // namespace msd
