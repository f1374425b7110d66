// A running scene: the model ticking at its control rate inside the audio callback, the
// mapping from model attributes to voice parameters, and the voices (docs/design.md).
// The live host and `msdsynth render` both drive a scene through Process(), one code path.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "engine/defs.h"
#include "engine/msd_message.h"
#include "engine/msd_program.h"

#include "instruments/play/scene_snapshot.h"

namespace msd {

// A MIDI channel message at a sample offset inside the block being processed.
struct MidiMessage {
  std::uint32_t frame = 0;  // 0 .. frames-1 of the current Process() call
  std::uint8_t status = 0, data1 = 0, data2 = 0;
};

struct SceneEdit;  // instruments/play/scene_edit.h

enum class CcParam : std::uint8_t;     // instruments/scene/scene.h
enum class SourceKind : std::uint8_t;  // instruments/scene/scene.h

// A change from another thread (terminal, GUI, OSC): plain data, copied through an SPSC
// queue. Each kind carries its own payload (namespace scene_command, aliased in SceneCommand).
namespace scene_command {
// A point on up to three model axes (-1: unused); the other axes keep where the held mass was.
struct Point {
  float at[3] = {0, 0, 0};
  std::int8_t axes[3] = {0, 1, 2};
};
struct ControlChange {
  int cc = 0;       // behaves as that MIDI CC (0..127, kPitchBendCc, kAftertouchCc)
  float value = 0;  // 0..127
};
struct SetTonic {
  float note = 60;  // MIDI note, may be fractional
};
struct Grab {
  int mass = -1;  // this mass (creation number), or -1: the one nearest the point
  Point point;
};
struct MoveGrab {
  Point point;
};
struct Release {};
struct Throw {  // release with `speed`: the next tick moves the mass by speed/tickRate
  Point point;
  float speed[3] = {0, 0, 0};  // model units per second, on point.axes
};
struct SetLinkGroup {  // LinkGroups()[group]: `param` := value, model units
  int group = 0;
  CcParam param{};
  float value = 0;
};
struct Edit {  // install an edit prepared by PrepareEdit; the player owns it from here on
  SceneEdit* edit = nullptr;
};
struct SetTickRate {  // from the next tick (clamped to 1 Hz .. the sample rate)
  double hz = 200;
};
struct SetIntegrator {  // refused (counted) for models too large to keep every
                        // integrator's scratch (CanSwitchIntegrator)
  IntegratorKind kind = IntegratorKind::kMsd;
  int substeps = 1;  // 1..64
};
struct Bang {};  // one tick now: msd's clock (tick_rate = "external")
}  // namespace scene_command

struct SceneCommand {
  using Point = scene_command::Point;
  using ControlChange = scene_command::ControlChange;
  using SetTonic = scene_command::SetTonic;
  using Grab = scene_command::Grab;
  using MoveGrab = scene_command::MoveGrab;
  using Release = scene_command::Release;
  using Throw = scene_command::Throw;
  using SetLinkGroup = scene_command::SetLinkGroup;
  using Edit = scene_command::Edit;
  using SetTickRate = scene_command::SetTickRate;
  using SetIntegrator = scene_command::SetIntegrator;
  using Bang = scene_command::Bang;

  std::variant<ControlChange, SetTonic, Grab, MoveGrab, Release, Throw, SetLinkGroup, Edit,
               SetTickRate, SetIntegrator, Bang>
      payload;

  SceneCommand() = default;
  template <typename P>
  SceneCommand(const P& p) : payload(p) {}  // NOLINT: a payload is a command
  template <typename P>
  const P* As() const {
    return std::get_if<P>(&payload);
  }
};

// Links that share a name, for the GUI's sliders: the parameters of the first, as loaded, in
// model units (hasRestLength false: each link's L0 is its length at creation).
struct LinkGroup : LinkParams {
  std::string name;
  std::vector<int> links;  // creation numbers
};

// Why a command was refused (SceneCounters::refused; `play` prints each that happened).
enum class Refusal : std::uint8_t {
  kIntegrator,      // SetIntegrator out of range, or the model too large to switch live
  kPolyTickRate,    // [scene] polyphony ticks its copies every sample: no tick rate to set
  kPolyIntegrator,  // the copies keep the integrator they were built with
  kPolyBang,        // the copies follow the audio clock, not bangs
  kPolyTonic,       // no scale voice to retune
  kPolyEdit,        // an msd message the copies cannot take (structure, walls, reset...)
  kPolyGet,         // a get of links, a statistic or a flat list: the copies answer masses only
  kCount
};
inline constexpr int kRefusals = static_cast<int>(Refusal::kCount);
const char* RefusalText(Refusal r);  // one phrase, for `play`'s summary

struct SceneCounters {
  std::uint64_t ticks = 0;
  std::uint64_t ticksBatched = 0;      // of them, run by the audio-rate batch path
  std::uint64_t guardEvents = 0;       // masses reset by the model's guard
  std::uint64_t samplesSanitised = 0;  // NaN/Inf replaced by 0 at the output
  std::uint64_t midiEvents = 0;
  std::uint64_t commandsRefused = 0;      // every refusal below, summed
  std::uint64_t refused[kRefusals] = {};  // by Refusal
  // msd messages (scheduled, edited, commanded): applied, and counted no-ops whose mass or
  // link no longer existed, or whose creation found no room reserved.
  std::uint64_t messagesApplied = 0, messagesMissing = 0, messagesNoRoom = 0;
  // Timed commands (ApplyAt) applied at once because every held slot was taken.
  std::uint64_t timedOverflow = 0;
  // [scene] polyphony: notes that stole a copy, and notes above the playable range clamped
  // to it (the first of them, -1: none).
  std::uint64_t notesStolen = 0, notesClamped = 0;
  int firstClampedNote = -1, clampedToNote = -1;  // and the highest playable note it sounds as
};

class Scene;      // the loaded definition (scene file or msd script)
class Polyphony;  // instruments/play/polyphony.h

class ScenePlayer {
 public:
  // Builds everything (allocates); off the audio thread. Throws std::runtime_error.
  ScenePlayer(std::shared_ptr<const Scene> scene, double sampleRate, int maxBlockFrames);
  ~ScenePlayer();
  ScenePlayer(const ScenePlayer&) = delete;
  ScenePlayer& operator=(const ScenePlayer&) = delete;

  int Channels() const;  // 1..kMaxChannels
  double SampleRate() const;
  // Audio thread only: no allocation, lock, wait or I/O. `out` holds frames*Channels()
  // interleaved floats; `midi` is sorted by frame. Ticks span block edges exactly.
  void Process(std::span<const MidiMessage> midi, std::span<float> out, int frames) noexcept;
  void Apply(const SceneCommand& command) noexcept;  // audio thread only
  // Audio thread only: `command` applies just before the first tick that falls on a sample at
  // or after `atSample` (SampleClock's count), so a timed OSC bundle lands on its tick exactly;
  // at once when that sample has passed. Held in kMaxTimed preallocated slots, in arrival
  // order; when they are all taken it applies at once and counts timedOverflow.
  static constexpr int kMaxTimed = 256;
  void ApplyAt(const SceneCommand& command, std::int64_t atSample) noexcept;
  // Samples rendered since this player started (the tick clock's count). Audio thread, or
  // from a tick observer.
  std::int64_t SampleClock() const;
  SceneCounters Counters() const;  // audio thread, or after it stopped

  // msd messages while playing (instruments/play/scene_edit.h): any message of the vocabulary
  // (engine/msd_message.h), structural or not. Control thread, one thread at a time.
  // PrepareEdit brings the player's copy of the model up to date with the live one,
  // parses and resolves the message on it, applies it there and compiles the tick plan; send
  // the result in a SceneCommand{Edit}. If the command cannot be posted, CancelEdit takes it
  // back and the copy forgets it. Throws ScriptError "edit: FIELD: problem" for a bad
  // message (the copy does not change), or when kMaxEditsInFlight edits wait.
  static constexpr int kMaxEditsInFlight = 192;  // EditMailbox::kMaxInFlight
  SceneEdit* PrepareEdit(const std::string& message);
  // The same for a message already parsed (engine/msd_message.h: the OSC door's way in).
  SceneEdit* PrepareMessage(const MsdMessage& message);
  void CancelEdit(SceneEdit* edit);
  // A message that answers (get in any of msd's forms, massesPosL..., infosL) resolved on the
  // copy, for Answer on the audio thread: one op, or one an element of `get SEL e1 e2 ...`.
  // Control thread; throws ScriptError "get: FIELD: problem".
  std::vector<MsdOp> ResolveAnswers(const MsdMessage& message);
  // On a [scene] polyphony scene, only the messages its copies play are taken (force,
  // position and speed of masses; K, D and L0 of links; on every sounding copy, and K, D, L0
  // on the copies that start later): any other throws ScriptError "edit: polyphony: ...",
  // counted as Refusal::kPolyEdit.
  // Control thread: frees the edits the audio thread is done with; returns how many.
  int CollectEdits();
  // Edits installed with their off-thread plan, and those whose plan did not fit the live
  // structure (then the tick rebuilt it in place). Audio thread, or after it stopped.
  // An edit that left the structure as it was (setK, forceX...) compiles no plan and counts as
  // installed; EditsWithoutPlan counts those.
  std::uint64_t EditsInstalled() const;
  std::uint64_t EditsRebuiltInPlace() const;
  std::uint64_t EditsWithoutPlan() const;
  // How often the copy was rebuilt from the state at load because the live model ran a
  // scheduled structural message before an edit that the copy had run after it (control thread).
  std::uint64_t CopyResyncs() const;
  // How often the copy became the base from which a resync starts, and the edits a resync
  // would replay now: at most EditMailbox::kRebaseAfter + kMaxEditsInFlight (control thread).
  std::uint64_t CopyRebases() const;
  std::size_t EditReplayLength() const;
  // Masses + links of the model as the edits prepared so far leave it (control thread): the
  // size a live clock setting is checked against (instruments/play/tick_budget.h).
  std::size_t EditedElements() const;
  // Whether the model's state at load is made (instruments/play/load_state.h): at load only when
  // the scene's script schedules a reset, else at the first edit. Any thread.
  bool StateAtLoadMade() const;

  // The scene's [[gesture]] list (its demo) is not played from here on: the hosts call it when
  // the notes come from elsewhere (render --midi, play, the plugin; docs/scenes.md). Before
  // the first Process, or off the audio thread while it does not run.
  void SkipGestures();
  // Load-time warnings (stability of the scheme), one line each. Any thread, after construction.
  const std::vector<std::string>& Warnings() const;
  // Model attributes by creation number, for traces and display: what = 0 position,
  // 1 speed, 2 force. Audio thread, or from the thread that calls Process offline.
  double MassValue(int massId, int axis, int what) const;
  int Dims() const;
  // A §5.2 descriptor of the whole object (SourceKind kMeanPosition..kStdLength) on `axis`,
  // as [[map]] reads it. Audio thread (no allocation), or offline.
  double Descriptor(SourceKind source, int axis) const;
  // Runs a `get` op (verb kGet, engine/msd_program.h) on the live model: the answers of
  // `simulate --answers`, element by element. Audio thread (no allocation), or offline.
  // On a [scene] polyphony scene the masses' values are those of the newest sounding copy
  // (Polyphony::Newest), or of the model at rest when no note sounds.
  void Answer(const MsdOp& op, MsdAnswerSink& sink) const noexcept;
  // Why the scene cannot answer `get`, or "" when it can: a [scene] polyphony scene answers
  // its masses one by one (massesPos, massesSpeeds, massesForces, by number, id or name), not
  // its links' values, statistics or flat lists (its copies are not the model those read).
  // Counted as Refusal::kPolyGet when it is not "". Control thread.
  std::string GetRefusal(const MsdMessage& message);
  double TickRate() const;  // Hz, as it is now (kSetTickRate changes it)
  IntegratorKind Integrator() const;
  int Substeps() const;
  // Whether kSetIntegrator can switch this scene's model on the audio thread (models up to
  // 65,536 position values keep every integrator's scratch). Any thread, after construction.
  bool CanSwitchIntegrator() const;
  // The copies of a [scene] polyphony scene (instruments/play/polyphony.h), or null.
  const Polyphony* Polyphonic() const;
  // Display (instruments/play/scene_snapshot.h). MakeSnapshot allocates one with room for this
  // scene (any thread but the audio one); Snapshot fills it within its capacity without
  // allocating (audio thread, or the thread that calls Process offline).
  SceneSnapshot MakeSnapshot() const;
  void Snapshot(SceneSnapshot& out) const;
  // Link groups by name, as loaded (any thread, after construction).
  const std::vector<LinkGroup>& LinkGroups() const;
  // Called after every `everyTicks`-th tick (when Ticks() is a multiple of it), on the thread
  // that calls Process (offline traces; keep it null on the live audio thread unless it is
  // real-time safe). The audio-rate batch path runs the ticks between two calls in one go.
  void SetTickObserver(std::function<void(const ScenePlayer&)> observer,
                       std::int64_t everyTicks = 1);
  // Ticks done so far (Counters().ticks without the copy). Audio thread, or a tick observer.
  std::int64_t Ticks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Loads a bundled preset by name ("additive", "granular", "scale13") or a scene file path
// (*.toml) or an msd script (*.msd). Throws std::runtime_error with "FILE:LINE: FIELD: ...".
std::shared_ptr<const Scene> LoadScene(const std::string& presetOrPath);

}  // namespace msd
