// [scene] polyphony = N (docs/scenes.md, "Polyphony"): N copies of an audio-rate model, each
// played by one note and retuned to it (instruments/play/retune.h), heard through its own mics.
// A note takes a free copy first, else steals the oldest: the stolen copy fades out over
// 5 ms, is put back to its state at load and then starts the new note. Note-off adds the
// binding's release damping (release_s); CC 64 holds released notes while down. The scene's
// other CC bindings ([[cc]]) set their links' K, D or L0 on every copy, and a copy that
// starts a note later takes them too (K and D scaled by its retuning).
//
// Layout: where the model allows (engine/wide_model.h), the copies' state is laid out across
// copies and ticked as one wide model, a group of lanes at a time
// (instruments/play/wide_physics.h), with the same samples as ticking them one by one; otherwise
// they are ticked one by one. A free copy is taken lowest first, so the sounding copies gather in
// the low groups, and a group with no copy sounding is not ticked: idle copies cost nothing.
// Everything is built at load; the audio-thread calls allocate nothing.
//
// MPE (docs/mpe.md, instruments/play/mpe.h): a note is keyed by its channel too when that channel
// is in a zone, and its copy follows its channel's bend, pressure and slide through the
// scene's [[expression]] tables; the master channel's bend adds to every note of its zone and
// its CCs act as [[cc]] bindings on every copy. A pitch retunes the copy continuously (K·s of
// retune.h for the bent note), gliding linearly over kGlideSeconds to each new bend.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "instruments/play/expression.h"
#include "instruments/play/listen.h"
#include "instruments/play/mpe.h"
#include "instruments/play/physics.h"
#include "instruments/play/retune.h"
#include "instruments/scene/scene.h"

namespace msd {

class WidePhysics;  // instruments/play/wide_physics.h

// kAuto: wide when the model allows it; kLoop: one copy at a time (to compare).
enum class PolyphonyLayout { kAuto, kLoop };

struct PolyphonyCounters {
  std::uint64_t notes = 0, steals = 0, clamped = 0;
  int firstClamped = -1;  // the first note clamped to the playable range (-1: none yet)
};

class Polyphony {
 public:
  static constexpr double kFadeSeconds = 0.005;
  static constexpr double kGlideSeconds = 0.001;  // a bend's retuning glides over this,
  static constexpr int kGlideStride = 8;          // K·s set every 8 samples of it and at its end
  // Off the audio thread: builds the copies and analyses the model for retuning.
  Polyphony(const SceneDef& def, double sampleRate,
            PolyphonyLayout layout = PolyphonyLayout::kAuto);
  ~Polyphony();

  // Load-time notes: retuned or not, and the playable range.
  const std::string& LoadNote() const { return tuning_.note; }
  const Retuning& Tuning() const { return tuning_; }
  // How the copies are ticked: wide (with the instruction set) or one by one, and why.
  const std::string& LayoutNote() const { return layoutNote_; }
  bool Wide() const { return wide_ != nullptr; }

  // Audio thread: no allocation, lock or wait.
  void NoteOn(int note, int velocity) noexcept { NoteOn(0, note, velocity); }
  void NoteOff(int note) noexcept { NoteOff(0, note, 64); }
  // On MIDI channel `ch` (0..15); the release velocity is an [[expression]] source.
  void NoteOn(int ch, int note, int velocity) noexcept;
  void NoteOff(int ch, int note, int releaseVelocity) noexcept;
  void Sustain(bool down) noexcept;
  // A [[cc]] binding's controller (0..127, kPitchBendCc, kAftertouchCc) at `value` (0..127).
  void ControlChange(int cc, double value) noexcept;
  void Midi(std::uint8_t status, std::uint8_t d1, std::uint8_t d2) noexcept;
  // Ticks every sounding copy once and adds its mics into one interleaved frame.
  void Frame(float* frame, int channels) noexcept;

  // The commands of a running scene (ScenePlayer's polyphonic strategy), on the copies.
  // A link's K, D or L0 (model units, before retuning) on every copy, and on the copies that
  // start a note later, as a [[cc]] binding does.
  void SetLinkParam(CcParam param, int link, double value) noexcept;
  // An msd force, position or speed (engine/msd_message.h kForce, kPosition, kSpeed) on
  // mass `id` of every sounding copy: what they are playing now.
  void AddForce(int id, int axis, double f) noexcept;
  void SetPosition(int id, int axis, double x) noexcept;
  void SetSpeed(int id, int axis, double v) noexcept;
  // The hand (grab, move, release, throw; a scripted drag): mass `id` of every sounding copy
  // is held before each tick at at[k] on axis axes[k] (k < 3; -1: unused), until let go.
  // A throw's `speed` (model units per tick, on the held axes) is given to the mass as it is
  // let go. A drag moves the hand in a straight line from where the mass is in the first
  // sounding copy to `to` (one value an axis) over `ticks`, then lets go.
  void Hold(int id, const float* at, const std::int8_t* axes) noexcept;
  void MoveHand(const float* at, const std::int8_t* axes) noexcept;
  void LetGo(const float* speed = nullptr, const std::int8_t* axes = nullptr) noexcept;
  void Drag(int id, const double* to, int dims, std::int64_t ticks) noexcept;
  int Held() const { return held_; }

  int Copies() const { return static_cast<int>(copies_.size()); }
  int Sounding() const;
  // The copy playing `note` (not fading), or -1; its model (tests and traces).
  int CopyOfNote(int note) const;
  const ModelAccess& CopyModel(int copy) const { return *copies_[copy].access; }
  // The copy whose note started last among those sounding (held, sustained, released or
  // fading), or null when none sounds: what a `get` of a polyphonic scene answers from.
  const ModelAccess* Newest() const noexcept;
  const PolyphonyCounters& Counters() const { return counters_; }
  const MpeZones& Zones() const { return mpe_; }
  // The pitch the copy sounds now, as a note number (fractional while bent; the note itself
  // when untuned), and the one it glides to.
  double CopyPitch(int copy) const { return copies_[copy].note + copies_[copy].pitch; }
  const ExpressionSources& CopySources(int copy) const { return copies_[copy].sources; }
  double CopyPitchTarget(int copy) const { return copies_[copy].note + copies_[copy].pitchTarget; }
  // The note a played note sounds as (clamped to the playable range when retuned).
  int PlayedNote(int note) const;

 private:
  enum class State : std::uint8_t { kFree, kHeld, kSustained, kReleased, kFading };
  struct Copy {
    std::unique_ptr<Physics> physics;  // one by one; null when wide
    ModelAccess* access = nullptr;     // the copy's model: its Physics or its lane
    std::unique_ptr<Microphones> mics;
    State state = State::kFree;
    int note = -1, pendingNote = -1, pendingVelocity = 0;
    int channel = 0, pendingChannel = 0;
    ExpressionSources sources;  // its channel's bend, pressure, slide; its release velocity
    // Semitones added to the note by the pitch expressions: where it is and where it glides.
    double pitch = 0, pitchTarget = 0, pitchStep = 0;
    int glideLeft = 0;
    double values[kMaxExpressions] = {};      // each [[expression]]'s value for this note
    double force = 0, amount = 0, speed = 0;  // the exciters' values (the bindings' or set)
    std::uint64_t order = 0;                  // when its note started: the oldest is stolen
    std::int64_t ticks = 0;
    double scale = 1;     // the stiffness scale of its note
    double gain = 1;      // the fade, or an untuned model's release envelope
    double gainStep = 1;  // per sample: multiplied in while released untuned
    double fadeFrom = 1;  // the gain when the steal began
    int fadeLeft = 0;     // samples of the steal fade still to go
    int quiet = 0;        // samples in a row under the silence floor while released
    double releaseTicks = 0;
    double extra = 0;  // the release's stiffness-proportional damping (ReleaseDamping)
    bool retuned = false;
  };
  const NoteBinding* BindingOf(int note) const;
  void Start(Copy& c, int ch, int note, int velocity) noexcept;
  // The copy of `note` on channel `ch` (on any channel, when `ch` is in no MPE zone), or null.
  Copy* Find(int ch, int note) noexcept;
  bool Keyed(int ch) const noexcept { return mpe_.RoleOf(ch) != MpeZones::Role::kNone; }
  // [[expression]]: a source of channel `ch` changed (a master's: every note of its zone).
  void ChannelSource(int ch, ExpressionSource source, double value) noexcept;
  void SetSource(Copy& c, ExpressionSource source, double value) noexcept;
  // The copy's expression values from its sources: pitch target, links, mics, exciters.
  void Express(Copy& c, bool starting) noexcept;
  void ApplyExpressionLinks(Copy& c) noexcept;
  // K·s for the copy's note and pitch now, and its links set again.
  void Retune(Copy& c) noexcept;
  double ScaleOf(const Copy& c) const noexcept;
  void HoldForces(Copy& c) noexcept;  // [[note]] hold = true: force x pressure, this tick
  void Release(Copy& c) noexcept;
  void Free(Copy& c) noexcept;
  // Sets the copy's links to the bindings' K and D (scaled by s, plus the release's `extra`
  // damping) and their L0, as far as they are known: tuning_'s table, changed by CCs.
  void ApplyLinks(Copy& c, double extra) noexcept;
  // Keeps a link's value for the copies (tuning_'s table or otherLinks_); false when the
  // table of other links is full.
  bool StoreLink(CcParam param, int link, double value) noexcept;
  void MoveHeld() noexcept;  // before a tick: the held mass where the hand is

  const SceneDef& def_;
  Retuning tuning_;
  MpeZones mpe_;
  ExpressionSources channel_[16];  // what each channel last said
  double masterBend_[16] = {};     // a zone master's bend (-1..1), by master channel
  // Whether the channel has sent channel pressure: until it has, a note's pressure is its
  // velocity (a keyboard without aftertouch still bows and holds).
  bool pressureSent_[16] = {};
  int glideSamples_ = 48;
  bool pitchExpression_ = false;  // a [[expression]] has param = pitch (else MPE bends do)
  bool linkExpression_ = false, holdForce_ = false;
  // Per [[expression]] on links: each link's place in tuning_.links (retuned: K scaled by s, a
  // release's damping added to D), or -1.
  std::vector<std::vector<int>> linkRetuned_;
  // L0 of tuning_.links set by a CC (NaN: as loaded), and links outside that table (the
  // hammers') given a CC value: (param, link, value), preallocated.
  std::vector<double> restLength_;
  struct LinkValue {
    CcParam param;
    int link;
    double value;
  };
  std::vector<LinkValue> otherLinks_;
  std::size_t otherCount_ = 0;
  bool linksChanged_ = false;  // some CC changed a link: a starting copy applies tuning_'s table
  std::unique_ptr<WidePhysics> wide_;
  int groupLanes_ = 1;
  std::string layoutNote_;
  std::vector<Copy> copies_;
  std::uint64_t nextOrder_ = 0;
  int fadeSamples_ = 240;
  bool pedal_ = false;
  PolyphonyCounters counters_;
  // The hand: the mass held (-1: none), its point on every axis and which axes it holds;
  // a drag's start, end and samples (done, total).
  int held_ = -1;
  double hand_[kMaxDims] = {};
  bool handAxes_[kMaxDims] = {};
  double dragFrom_[kMaxDims] = {}, dragTo_[kMaxDims] = {};
  std::int64_t dragDone_ = 0, dragTicks_ = 0;
};

}  // namespace msd
