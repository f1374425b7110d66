// A scene: model + mapping + MIDI bindings + voices (docs/design.md), as loaded from a scene
// file (docs/scenes.md) or an msd script. Definition structs map one to one onto the
// scene file; all units are converted to model units (Te = 1) at load.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/defs.h"
#include "engine/mass_def.h"
#include "engine/msd_message.h"
#include "instruments/scene/flock_generator.h"
#include "instruments/scene/msd_script.h"
#include "synth/io/sound_file.h"

namespace msd {

// What a mapping reads from the model (§4.5.3 attributes, §5.2 descriptors).
enum class SourceKind : std::uint8_t {
  kPosition,
  kSpeed,
  kForce,   // of one mass, on one axis
  kLength,  // of one link
  kMeanPosition,
  kStdPosition,
  kMeanSpeed,
  kStdSpeed,
  kMeanForce,
  kStdForce,  // all masses
  kMeanLength,
  kStdLength,  // all links
};

// What a mapping drives.
enum class TargetKind : std::uint8_t {
  kPartialAmplitude,  // additive voice: partial `index`
  kPartialFrequency,  // additive voice: partial `index`, Hz
  kHeadPosition,      // granular voice: read head `index`, 0..1 in the source
  kHeadGain,          // granular voice: read head `index`
  kScaleAmplitude,    // evolving scale: degree `index`
};

struct MappingDef {
  SourceKind source = SourceKind::kSpeed;
  int mass = -1;  // creation number (mass sources)
  int link = -1;  // creation number (link sources)
  int axis = 0;
  bool absolute = false;              // take |value| first
  double inMin = 0.0, inMax = 1.0;    // clamped and normalised to 0..1
  double curve = 1.0;                 // y = t^curve
  double outMin = 0.0, outMax = 1.0;  // then scaled
  TargetKind target = TargetKind::kPartialAmplitude;
  int voice = 0;  // index into SceneDef::voices
  int index = 0;
  int line = 0;  // where it was defined, for messages
};

enum class VoiceKind : std::uint8_t { kAdditive, kGranular, kScale, kSine };

struct VoiceDef {
  VoiceKind kind = VoiceKind::kAdditive;
  std::string name;
  float gain = 1.0f;
  float glideSeconds = 0.0f;  // additive and scale: amplitude glide; 0: one tick
  // additive
  std::vector<float> frequencies;  // Hz, one per partial
  std::vector<float> pans;         // -1..1, empty for centre
  // granular
  std::string source;  // sound file path, resolved against the scene file's folder
  int heads = 8;
  float grainSeconds = 0.08f;
  float density = 40.0f;  // grains per second per head
  float pitch = 1.0f;
  float positionJitter = 0.0f;
  // evolving scale
  float tonic = 60.0f;  // MIDI note
  // sine: polyphony and envelope
  int polyphony = 16;
  float attack = 0.005f, decay = 0.1f, sustain = 0.7f, release = 0.3f;
  bool playsNotes = false;  // sine voice: MIDI notes start and stop it
};

// What a note does to its masses (docs/scenes.md, "Exciters"): push (a force impulse), strike
// (a hammer mass thrown at the mass) or pluck (displace the mass and let it go).
enum class ExciterKind : std::uint8_t { kForce, kStrike, kPluck };

// A MIDI note excites masses, scaled by velocity.
struct NoteBinding {
  ExciterKind type = ExciterKind::kForce;
  int low = 0, high = 127;
  std::vector<int> masses;    // creation numbers
  int axis = 0;               // used unless axisFromNote
  bool axisFromNote = false;  // axis = note - low (the 13-D scale: one axis per degree)
  double force = 1.0;         // at velocity 127
  // strike: one hammer mass per target (creation numbers, in SceneDef::hammerMasses), thrown
  // from the contact distance at `speed` model units per tick at velocity 127.
  std::vector<int> hammers;
  double hammerSpeed = 0.0;
  double contact = 1.0;  // the contact link's rest length = its Lmax
  // pluck: the displacement at velocity 127, on `axis`.
  double amount = 0.0;
  // [scene] polyphony (docs/scenes.md, "Polyphony"): whether a note retunes its copy, and
  // release_s in ticks: a released note falls 20 dB in it (instruments/play/retune.h).
  bool retune = true;
  double releaseTicks = 0.0;
  // type = "force", hold = true (docs/mpe.md): no impulse at note-on; while the key is held,
  // force x the note's pressure (0..1) on every tick.
  bool hold = false;
  int line = 0;
};

// A microphone on one mass (docs/scenes.md, [[listen]]): its position (displacement from
// load), speed or force on one axis, times gain, into one channel or all, after an optional
// one-pole DC block.
enum class ListenWhat : std::uint8_t { kPosition, kSpeed, kForce };

struct ListenDef {
  int mass = -1;  // creation number
  int axis = 0;
  ListenWhat what = ListenWhat::kPosition;
  double gain = 1.0;
  int channel = -1;      // -1: every channel
  double dcBlockHz = 0;  // 0: none
  int line = 0;
};

enum class CcParam : std::uint8_t { kStiffness, kDamping, kRestLength, kTonic };

// A CC sets a link parameter of a named group, or the tonic, over a range. Pitch bend and
// channel (or polyphonic) aftertouch bind the same way, as the controllers kPitchBendCc and
// kAftertouchCc, their values scaled to 0..127.
inline constexpr int kPitchBendCc = 128;
inline constexpr int kAftertouchCc = 129;

struct CcBinding {
  int cc = 1;  // 0..127, kPitchBendCc or kAftertouchCc
  CcParam param = CcParam::kStiffness;
  std::vector<int> links;  // creation numbers
  int voice = -1;          // kTonic: the scale voice
  double outMin = 0.0, outMax = 1.0;
  int line = 0;
};

// Scripted gestures for offline work, in ticks.
struct GestureDef {
  enum class Kind : std::uint8_t { kGrab, kForce, kControlChange, kNote };
  Kind kind = Kind::kForce;
  std::int64_t tick = 0;
  std::int64_t durationTicks = 0;  // kGrab: drag time, then release (thrown)
  int mass = -1;                   // creation number
  std::vector<double> to;          // kGrab: where the drag ends
  int axis = 0;
  double value = 0.0;  // force, CC value, or velocity
  int number = 0;      // CC number or note
  int line = 0;
};

// One entry of what the OSC stream sends every K ticks (docs/osc.md; [osc] or [[osc]]):
// a `get` selector over some masses or links, or a §5.2 descriptor of the whole object.
struct OscEntryDef {
  bool descriptor = false;
  MsdSelector selector = MsdSelector::kMassesPos;  // a selector
  bool byName = false;                             // its L form: the name first
  SourceKind source = SourceKind::kMeanPosition;   // a descriptor (kMeanPosition..kStdLength)
  std::vector<int> ids;                            // creation numbers; empty: every element
  std::string address;                             // empty: /msd/<what>
  std::string what;                                // as written (mean_position, massesPos, ...)
};
// Per-note expression of a polyphonic scene (docs/mpe.md, [[expression]]): a source of the
// note's channel (its MPE member channel, or the one channel as a whole) drives a parameter
// of the note's copy through out = [min, max] and a curve.
enum class ExpressionSource : std::uint8_t { kBend, kPressure, kSlide, kReleaseVelocity };
enum class ExpressionParam : std::uint8_t {
  kPitch,       // semitones added to the note: the copy retuned (instruments/play/retune.h)
  kStiffness,   // K of `links` (before retuning, as a [[cc]])
  kDamping,     // D of `links`
  kRestLength,  // L0 of `links`
  kForce,       // a force [[note]]'s force (a held one's force on each tick)
  kAmount,      // a pluck [[note]]'s amount
  kSpeed,       // a strike [[note]]'s hammer speed (model units per tick, converted at load)
  kGain,        // a mic's gain ([[listen]] `mic`, or every mic)
};
inline constexpr int kMaxExpressions = 16;

struct ExpressionDef {
  ExpressionSource source = ExpressionSource::kPressure;
  ExpressionParam param = ExpressionParam::kPitch;
  std::vector<int> links;         // K, D, L0: creation numbers
  int mic = -1;                   // kGain: the [[listen]]'s index; -1: every mic
  bool followsBendRange = false;  // pitch from bend with no `out`: ± the channel's bend range
  double outMin = 0.0, outMax = 1.0;
  bool exponential = false;  // curve = "exp": min (max/min)^t
  int line = 0;
};

// [mpe] (docs/mpe.md): a zone set in the scene, as an MPE Configuration Message (RPN 6) would.
struct MpeDef {
  bool zone = false;        // false: no zone until a controller sends RPN 6
  bool upper = false;       // the upper zone (master channel 16) instead of the lower (1)
  int members = 15;         // member channels, 1..15
  double bendRange = 48.0;  // member channels' pitch bend range, semitones (RPN 0)
};
inline constexpr double kMaxBendRange = 96.0;

inline constexpr int kMaxPolyphony = 256;
// [scene] channels: at most this many outputs (a .mdl model's outputs too, kMaxMdlOutputs).
// Every block buffer of the players and hosts is sized for it at load (docs/scenes.md).
inline constexpr int kMaxChannels = 64;
// The retuning's modal analysis (instruments/play/retune.h) is a dense n x n eigenproblem over the
// mobile masses' degrees of freedom (mobile masses x dims): O(n^2) memory, O(n^3) time. At
// most this many, about 0.1 GB and under a second (docs/reliability.md).
inline constexpr int kMaxModalDofs = 1024;

// [model] tick_rate and ticks_every (docs/scenes.md): when the model ticks. The TOML is
// unchanged: tick_rate = N (kRate), "audio" (kAudio) or "external" (kExternal); ticks_every = N.
struct Clock {
  enum class Kind {
    kRate,      // the sample clock: `hz` ticks a second, or a tick every `everySamples` samples
    kAudio,     // one tick per output sample, at the rate the scene was loaded for
    kExternal,  // a tick per `bang` only
  };
  Kind kind = Kind::kRate;
  // Ticks per second, by which the scene's seconds and Hz were converted to ticks. kAudio: the
  // rate the scene was loaded for (SceneAtRate loads it again for another).
  double hz = 200.0;
  // ticks_every = N (> 0): a tick every N samples instead of `hz`; 0: none. Only with kRate
  // in a file (the loader refuses it beside "audio" or "external").
  int everySamples = 0;

  bool Audio() const { return kind == Kind::kAudio; }
  bool External() const { return kind == Kind::kExternal; }
  // Samples between ticks when they are fixed (kAudio: 1; ticks_every: N), else 0.
  int SamplesPerTick() const { return Audio() ? 1 : everySamples; }
};

struct SceneDef {
  std::string name;
  std::string description;
  std::string file;  // where it came from
  int dims = 2;
  Clock clock;
  std::string sourceText;  // audio-rate scenes: the file's text, to load again at a rate
  IntegratorKind integrator = IntegratorKind::kMsd;
  int substeps = 1;
  // [model] threads = N (issue 29): N threads tick the model (engine/tick_threads.h); the
  // command line's --threads overrides it (SetThreadsOverride, instruments/play/physics.h).
  int threads = 1;
  bool doublePrecision = true;
  int reserveMasses = 64, reserveLinks = 256;  // room for live creations (edit, OSC)
  int channels = 1;                            // 1..kMaxChannels
  float gain = 0.5f;
  // [scene] polyphony = N: N copies of an audio-rate model, one per sounding note
  // (instruments/play/polyphony.h); 0: the model alone.
  int polyphony = 0;
  double defaultSeconds = 10.0;
  // `render` with no MIDI plays one note (60, velocity 100) at this time; < 0: none. A .mdl
  // model's default (docs/mdl.md).
  double defaultNoteSeconds = -1.0;
  std::vector<MassDef> masses;
  std::vector<LinkDef> links;
  // .mdl points of a macro between its masses (engine Model::AddProxy): creation numbers.
  struct ProxyDef {
    int proxy = 0;
    std::vector<int> masses;
    std::vector<double> weights;
  };
  std::vector<ProxyDef> proxies;
  std::vector<double> wallMin, wallMax;  // per axis; empty: the default walls
  std::optional<MsdScript> script;       // an included msd script (or the whole scene)
  std::vector<MappingDef> mappings;
  std::vector<VoiceDef> voices;
  std::vector<NoteBinding> notes;
  std::vector<CcBinding> ccs;
  std::vector<ExpressionDef> expressions;  // [[expression]] (docs/mpe.md)
  MpeDef mpe;                              // [mpe]
  std::vector<ListenDef> listens;
  // strike hammers: masses and their contact links, added after the script's masses.
  std::vector<MassDef> hammerMasses;
  std::vector<LinkDef> hammerLinks;
  std::vector<GestureDef> gestures;  // sorted by tick
  std::string demoMidi;              // a bundled MIDI file for `render` without --midi
  std::vector<std::string>
      meshFiles;                 // the mesh files its generators read (outputs may not be one)
  int oscEvery = 0;              // [osc] every: a stream bundle every K ticks (0: none)
  std::vector<OscEntryDef> osc;  // what it holds; empty: massesPos of every mass
  std::optional<FlockSceneDef> flock;  // [[generate]] type = "flock": at most one
};

class Scene {
 public:
  explicit Scene(SceneDef def) : def_(std::move(def)) {}
  const SceneDef& Def() const { return def_; }
  // Loads the granular sources at `sampleRate` (resampled when they differ); off the audio thread.
  std::vector<std::shared_ptr<const synth::SoundBuffer>> LoadSounds(double sampleRate) const;

 private:
  SceneDef def_;
};

// Parses a TOML scene file. Throws ScriptError "FILE:LINE: FIELD: problem".
// `sampleRate`: as for LoadSceneText.
SceneDef LoadSceneFile(const std::string& path, double sampleRate = 48000.0);
// The same for a scene held in memory; path names it in errors and anchors its relative paths.
// `sampleRate` is the output rate a tick_rate = "audio" scene is loaded for: its clock.hz, by
// which its seconds and Hz become ticks (ignored by other scenes).
SceneDef LoadSceneText(std::string_view text, const std::string& path, double sampleRate = 48000.0);
// An audio-rate scene loaded again for `sampleRate` when it was loaded for another; any other
// scene as it is. Off the audio thread. Throws ScriptError.
std::shared_ptr<const Scene> SceneAtRate(std::shared_ptr<const Scene> scene, double sampleRate);
// An msd script played as a scene: no voices, the model only.
SceneDef SceneFromMsdScript(const std::string& path);
// An empty scene of `dims` axes (`play --new D`): no masses, no voices, msd's defaults. LoadScene
// gives it for the names "new:1", "new:2" and "new:3".
SceneDef EmptyScene(int dims);
// Finds a bundled preset by name; returns the path or "" (see presets.cpp for the search).
std::string FindPreset(const std::string& name);

}  // namespace msd
