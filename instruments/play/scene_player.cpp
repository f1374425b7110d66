// The callback path shared by live play and `msdsynth render`: split the block at MIDI
// events and tick boundaries (so every event and tick lands on its sample), tick the model at its
// control rate, map its attributes to voice targets, render the voices.
#include "instruments/play/scene_player.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include "engine/denormals.h"
#include "instruments/play/edit_mailbox.h"
#include "instruments/play/exciters.h"
#include "instruments/play/grab_control.h"
#include "instruments/play/listen.h"
#include "instruments/play/mapping.h"
#include "instruments/play/output_guard.h"
#include "instruments/play/physics.h"
#include "instruments/play/polyphony.h"
#include "instruments/play/scene_edit.h"
#include "instruments/play/tick_clock.h"
#include "instruments/play/voices.h"
#include "instruments/scene/scene.h"

namespace msd {

// The player: a tick clock, the model (Physics), grabbing, the mapping, the voices and the
// edit mailbox, each a unit of its own; this ties them to the samples of a block.
//
// One block loop (Process): the block is cut at MIDI events; the player's mode (a strategy,
// below) runs the frames up to the next one, cutting them again at its ticks, timed commands
// and gestures; the output is scaled by the scene's gain and cleaned of NaN once, at the end.
// The modes: kControl ticks at the clock's rate and renders the voices between ticks;
// kAudio (tick_rate = "audio", mics only) ticks every sample, many at a time when nothing
// else happens; kPolyphonic ticks the sounding copies of [scene] polyphony every sample. Each
// mode also applies the commands (SceneCommand) and MIDI its way.
struct ScenePlayer::Impl {
  enum class Mode : std::uint8_t { kControl, kAudio, kPolyphonic };

  Impl(std::shared_ptr<const Scene> s, double rate, int maxBlock)
      : scene(SceneAtRate(std::move(s), rate)),
        def(scene->Def()),
        sampleRate(rate),
        maxBlockFrames(maxBlock),
        physics(MakePhysics(def, scene)),  // the state at load made at its first use
        // tick_rate = "audio": a tick every sample, at this rate (SceneAtRate loaded it for it)
        clock(rate, def.clock.hz, def.clock.SamplesPerTick(), def.clock.External()),
        grab(def.dims),
        voices(def, rate, maxBlock, scene->LoadSounds(rate)),
        mics(def.listens, *physics, rate),
        // An audio-rate scene heard through its mics only ticks every sample (kAudio).
        mode(def.clock.Audio() && def.voices.empty() && def.mappings.empty() ? Mode::kAudio
                                                                             : Mode::kControl),
        warnings(physics->StabilityWarnings()),
        colourById(ColourKeys(def)),
        linkGroups(LinkGroupsOf(def)) {
    voices.SetGlide(static_cast<float>(clock.TickSample(1) / sampleRate));
    // Small models keep every integrator's scratch rows, so the integrator can be switched
    // while playing (SceneCommand::SetIntegrator) without allocating.
    if (static_cast<std::size_t>(def.dims) * physics->MassCapacity() <= kSwitchableRows)
      physics->ReserveIntegratorScratch();
    mailbox = std::make_unique<EditMailbox>(*physics);  // after every reservation
    if (std::string note = physics->LoadThreadsNote(); !note.empty())
      warnings.push_back(std::move(note));
    if (def.polyphony > 0) {  // [scene] polyphony: copies of the model play the notes
      poly = std::make_unique<Polyphony>(def, rate);
      warnings.push_back(poly->LoadNote());
      mode = Mode::kPolyphonic;
    }
  }

  // ---- The block loop's step: the frames [pos, until) hold no MIDI event ----------------
  // Runs some of them (0 when it only ticked) in the player's mode; returns how many.
  int Run(float* out, int pos, int until) {
    switch (mode) {
      case Mode::kControl:
        return RunControl(out, pos, until);
      case Mode::kAudio:
        return RunAudio(out, pos, until);
      case Mode::kPolyphonic:
        return RunPolyphonic(out, pos, until);
    }
    return until - pos;
  }

  // kControl: a tick when one is due, else the voices up to the next tick (at most a
  // maxBlockFrames sub-block), the model held over them.
  int RunControl(float* out, int pos, int until) {
    if (clock.Due(sampleClock)) {
      Tick(true);
      return 0;
    }
    std::int64_t end = until;
    const std::int64_t untilTick = clock.Until(sampleClock);  // no overflow
    if (untilTick < end - pos) end = pos + untilTick;
    end = std::min<std::int64_t>(end, pos + maxBlockFrames);
    const int n = static_cast<int>(end - pos);
    Render(out + static_cast<std::size_t>(pos) * def.channels, n);
    sampleClock += n;
    return n;
  }

  // kAudio: a tick a sample. A run with nothing but the mics between ticks is one call
  // (Physics::StepListening); a tick with something to do first is one on its own.
  int RunAudio(float* out, int pos, int until) {
    const int ch = def.channels;
    float* frame = out + static_cast<std::size_t>(pos) * ch;
    const int run = UnattendedTicks(until - pos);
    if (run > 0) {
      physics->StepListening(ticks, run, mics, frame, ch);
      ticks += run;
      ticksBatched += static_cast<std::uint64_t>(run);
      mailbox->PublishTicks(ticks);
    } else {
      Tick(false);
      mics.AddFrame(*physics, frame, ch);
    }
    const int n = std::max(run, 1);
    sampleClock += n;
    return n;
  }

  // kPolyphonic: each sample, its gestures, then a tick of every sounding copy heard through
  // its own mics.
  int RunPolyphonic(float* out, int pos, int until) {
    const int ch = def.channels;
    for (int i = pos; i < until; ++i) {
      ApplyTimed();
      PolyphonicGestures();
      poly->Frame(out + static_cast<std::size_t>(i) * ch, ch);
      ++ticks;
      ++sampleClock;
      Observe();
    }
    mailbox->PublishTicks(ticks);
    return until - pos;
  }

  // A tick of the one model: the timed commands and gestures due, the hand, the step; with
  // the clock (kControl, or a bang), the mappings to the voices and the clock's next tick.
  void Tick(bool clocked) {
    ApplyTimed();
    ApplyGestures();
    grab.BeforeStep(*physics, ticks);
    physics->BeforeTick(ticks);
    physics->Step();
    grab.AfterStep(*physics);
    if (clocked) MapToVoices(def.mappings, *physics, voices);
    ++ticks;
    mailbox->PublishTicks(ticks);
    if (clocked) clock.AfterTick(ticks, sampleClock);
    Observe();
  }

  // The tick observer, after every observeEvery-th tick.
  void Observe() {
    if (observer && ticks % observeEvery == 0) observer(*owner);
  }

  // How many of the next `most` audio-rate ticks have nothing to do but the tick itself: no
  // timed command, gesture, grab or observed tick; 0 when the next one has.
  int UnattendedTicks(int most) const {
    if (timedCount > 0 || !grab.Idle()) return 0;
    if (observer)  // the observed tick is run on its own, after the run
      most =
          static_cast<int>(std::min<std::int64_t>(most, observeEvery - 1 - ticks % observeEvery));
    if (nextGesture < def.gestures.size())
      most = static_cast<int>(std::min<std::int64_t>(most, def.gestures[nextGesture].tick - ticks));
    return std::max(most, 0);
  }

  // Timed commands due on this tick's sample, in arrival order (ScenePlayer::ApplyAt). A
  // held bang ticks from here; that tick does not re-enter.
  void ApplyTimed() {
    if (timedCount == 0 || applyingTimed) return;
    applyingTimed = true;
    int kept = 0;
    for (int i = 0; i < timedCount; ++i) {
      if (timed[i].atSample <= sampleClock)
        Apply(timed[i].command);
      else
        timed[kept++] = timed[i];
    }
    timedCount = kept;
    applyingTimed = false;
  }

  // Output: the gain, and NaN or Inf replaced by 0 (counted): once a block.
  void Finish(float* out, int samples) {
    const std::span<float> block(out, static_cast<std::size_t>(samples));
    for (float& v : block) v *= def.gain;
    sanitised += SanitiseOutput(block);
  }

  // ---- MIDI and commands, by mode ------------------------------------------------------
  void Midi(const MidiMessage& m) {
    ++midiEvents;
    if (mode == Mode::kPolyphonic) return poly->Midi(m.status, m.data1, m.data2);
    const int kind = m.status & 0xF0;
    if (kind == 0x90 && m.data2 > 0)
      NoteOn(m.data1, m.data2);
    else if (kind == 0x80 || kind == 0x90)
      voices.NoteOff(m.data1);
    else if (kind == 0xB0)
      ControlChange(m.data1, m.data2);
    else if (kind == 0xE0)  // 14-bit pitch bend, 0..16383, to 0..127
      ControlChange(kPitchBendCc, static_cast<float>((m.data2 << 7 | m.data1) * (127.0 / 16383.0)));
    else if (kind == 0xD0)  // channel pressure
      ControlChange(kAftertouchCc, m.data1);
    else if (kind == 0xA0)  // polyphonic pressure: the key's pressure, as channel pressure
      ControlChange(kAftertouchCc, m.data2);
  }

  void Apply(const SceneCommand& c) {
    if (mode == Mode::kPolyphonic)
      ApplyPolyphonic(c);
    else
      ApplyToModel(c);
  }

  // kControl and kAudio: the one model, its hand, clock and voices.
  void ApplyToModel(const SceneCommand& c) {
    if (const auto* cc = c.As<SceneCommand::ControlChange>()) {
      ControlChange(cc->cc, cc->value);
    } else if (const auto* t = c.As<SceneCommand::SetTonic>()) {
      for (size_t v = 0; v < def.voices.size(); ++v) voices.SetTonic(static_cast<int>(v), t->note);
    } else if (const auto* g = c.As<SceneCommand::Grab>()) {
      grab.Grab(*physics, *g);
    } else if (const auto* m = c.As<SceneCommand::MoveGrab>()) {
      grab.Move(*physics, *m);
    } else if (c.As<SceneCommand::Release>()) {
      grab.Release(*physics);
    } else if (const auto* th = c.As<SceneCommand::Throw>()) {
      grab.Throw(*physics, *th, clock.RateHz());
    } else if (const auto* r = c.As<SceneCommand::SetTickRate>()) {
      SetTickRate(r->hz);
    } else if (const auto* in = c.As<SceneCommand::SetIntegrator>()) {
      SetIntegrator(in->kind, in->substeps);
    } else if (const auto* ed = c.As<SceneCommand::Edit>()) {
      if (ed->edit) mailbox->Receive(ed->edit, owner, *physics, ticks);
    } else if (const auto* lg = c.As<SceneCommand::SetLinkGroup>()) {
      if (lg->group >= 0 && lg->group < static_cast<int>(linkGroups.size()) &&
          lg->param <= CcParam::kRestLength)
        for (int link : linkGroups[lg->group].links)
          physics->SetLinkParam(lg->param, link, lg->value);
    } else if (c.As<SceneCommand::Bang>()) {
      // One tick at the next sample; with the model's own clock, the next tick, now.
      if (clock.Bang(sampleClock)) Tick(true);
    }
  }

  // SceneCommand::SetTickRate: from the next tick on (TickClock::SetRate); an audio-rate
  // scene hands its timing to the clock (kControl) from here.
  void SetTickRate(double hz) {
    if (!std::isfinite(hz)) return;
    mode = Mode::kControl;
    voices.SetGlide(static_cast<float>(1.0 / clock.SetRate(hz, ticks, sampleClock)));
  }

  // SceneCommand::SetIntegrator: refused (counted) when the model is too large to hold
  // every integrator's scratch rows.
  void SetIntegrator(IntegratorKind kind, int substeps) {
    if (kind > IntegratorKind::kRk4 || substeps < 1 || substeps > kMaxSubsteps ||
        !physics->IntegratorScratchReserved()) {
      Refuse(Refusal::kIntegrator);
      return;
    }
    physics->SetIntegrator(kind, substeps);
  }

  void Refuse(Refusal why) { ++refused[static_cast<int>(why)]; }

  void ApplyGestures() {
    const auto& g = def.gestures;
    while (nextGesture < g.size() && g[nextGesture].tick <= ticks) {
      const GestureDef& e = g[nextGesture++];
      switch (e.kind) {
        case GestureDef::Kind::kGrab:
          grab.StartDrag(*physics, e.mass, e.to, e.durationTicks, ticks);
          break;
        case GestureDef::Kind::kForce:
          physics->AddForce(e.mass, e.axis, e.value);
          break;
        case GestureDef::Kind::kControlChange:
          ControlChange(e.number, static_cast<float>(e.value));
          break;
        case GestureDef::Kind::kNote:
          NoteOn(e.number, static_cast<int>(e.value));
          break;
      }
    }
  }

  void NoteOn(int note, int velocity) {
    for (const NoteBinding& b : def.notes) {
      if (note < b.low || note > b.high) continue;
      const int axis = b.axisFromNote ? note - b.low : b.axis;
      if (b.type == ExciterKind::kStrike) {
        Strike(b, velocity, *physics);
      } else if (b.type == ExciterKind::kPluck) {
        Pluck(b, velocity, *physics);
      } else {
        const double f = b.force * velocity / 127.0;
        for (int id : b.masses) physics->AddForce(id, axis, f);  // lands on the coming tick
      }
    }
    voices.NoteOn(note, velocity);
  }

  void ControlChange(int cc, float value) {
    for (const CcBinding& b : def.ccs) {
      if (b.cc != cc) continue;
      const double v = b.outMin + (std::clamp(value, 0.0f, 127.0f) / 127.0) * (b.outMax - b.outMin);
      if (b.param == CcParam::kTonic)
        voices.SetTonic(b.voice, static_cast<float>(v));
      else
        for (int link : b.links) physics->SetLinkParam(b.param, link, v);
    }
  }

  // kControl's frames between ticks: the voices, and the mics on the model as it is now,
  // held over the frames until the next tick.
  void Render(float* out, int frames) {
    const int ch = def.channels;
    voices.Render(out, frames, ch);
    if (!mics.Empty())
      for (int i = 0; i < frames; ++i)
        mics.AddFrame(*physics, out + static_cast<size_t>(i) * ch, ch);
  }

  // ---- kPolyphonic: the copies (instruments/play/polyphony.h) --------------------------------
  void PolyphonicGestures() {
    const auto& g = def.gestures;
    while (nextGesture < g.size() && g[nextGesture].tick <= ticks) {
      const GestureDef& e = g[nextGesture++];
      switch (e.kind) {
        case GestureDef::Kind::kNote:
          poly->NoteOn(e.number, static_cast<int>(e.value));
          break;
        case GestureDef::Kind::kControlChange:
          if (e.number == 64)
            poly->Sustain(e.value >= 64);
          else
            poly->ControlChange(e.number, e.value);
          break;
        case GestureDef::Kind::kForce:
          poly->AddForce(e.mass, e.axis, e.value);
          break;
        case GestureDef::Kind::kGrab:
          poly->Drag(e.mass, e.to.data(), std::min<int>(def.dims, static_cast<int>(e.to.size())),
                     e.durationTicks);
          break;
      }
    }
  }

  // A [scene] polyphony scene's commands: on its copies (instruments/play/polyphony.h), or refused
  // with a reason. The player's own model (drawn, answering `get`) takes the edits too.
  void ApplyPolyphonic(const SceneCommand& c) {
    if (const auto* cc = c.As<SceneCommand::ControlChange>()) {
      if (cc->cc == 64)
        poly->Sustain(cc->value >= 64);
      else
        poly->ControlChange(cc->cc, cc->value);
    } else if (const auto* g = c.As<SceneCommand::Grab>()) {
      poly->Hold(g->mass >= 0 ? g->mass : NearestMass(g->point), g->point.at, g->point.axes);
    } else if (const auto* m = c.As<SceneCommand::MoveGrab>()) {
      poly->MoveHand(m->point.at, m->point.axes);
    } else if (c.As<SceneCommand::Release>()) {
      poly->LetGo();
    } else if (const auto* th = c.As<SceneCommand::Throw>()) {
      float perTick[3];  // a tick every sample
      for (int k = 0; k < 3; ++k) perTick[k] = static_cast<float>(th->speed[k] / sampleRate);
      poly->MoveHand(th->point.at, th->point.axes);
      poly->LetGo(perTick, th->point.axes);
    } else if (const auto* lg = c.As<SceneCommand::SetLinkGroup>()) {
      if (lg->group >= 0 && lg->group < static_cast<int>(linkGroups.size()))
        for (int link : linkGroups[lg->group].links) poly->SetLinkParam(lg->param, link, lg->value);
    } else if (const auto* ed = c.As<SceneCommand::Edit>()) {
      if (!ed->edit) return;
      if (ed->edit->owner == owner) PlayOnCopies(*ed->edit);  // before Receive lets go of it
      mailbox->Receive(ed->edit, owner, *physics, ticks);
    } else if (c.As<SceneCommand::SetTickRate>()) {
      Refuse(Refusal::kPolyTickRate);
    } else if (c.As<SceneCommand::SetIntegrator>()) {
      Refuse(Refusal::kPolyIntegrator);
    } else if (c.As<SceneCommand::Bang>()) {
      Refuse(Refusal::kPolyBang);
    } else if (c.As<SceneCommand::SetTonic>()) {
      Refuse(Refusal::kPolyTonic);
    }
  }

  // The mass of the drawn model nearest the hand's point (the other axes at 0).
  int NearestMass(const SceneCommand::Point& p) {
    double at[kMaxDims] = {};
    for (int k = 0; k < 3; ++k)
      if (p.axes[k] >= 0 && p.axes[k] < def.dims) at[p.axes[k]] = p.at[k];
    physics->GrabAt(at);
    const int id = physics->GrabbedId();
    physics->Release();
    return id;
  }

  // An edit PolyphonyTakes: its op on the masses or links it named when it was prepared.
  void PlayOnCopies(const SceneEdit& e) {
    for (const MsdOp& op : e.program.ops)
      for (int id : e.ids) {
        switch (op.verb) {
          case MsdVerb::kForce:
            poly->AddForce(id, op.axis, op.value);
            break;
          case MsdVerb::kPosition:
            poly->SetPosition(id, op.axis, op.value);
            break;
          case MsdVerb::kSpeed:
            poly->SetSpeed(id, op.axis, op.value);
            break;
          case MsdVerb::kSetStiffness:
            poly->SetLinkParam(CcParam::kStiffness, id, op.value);
            break;
          case MsdVerb::kSetDamping:
            poly->SetLinkParam(CcParam::kDamping, id, op.value);
            break;
          case MsdVerb::kSetRestLength:
            poly->SetLinkParam(CcParam::kRestLength, id, op.value);
            break;
          default:
            break;
        }
      }
  }

  std::shared_ptr<const Scene> scene;
  const SceneDef& def;
  double sampleRate;
  int maxBlockFrames;
  std::unique_ptr<Physics> physics;
  TickClock clock;
  GrabControl grab;
  Voices voices;
  Microphones mics;
  Mode mode;
  std::unique_ptr<Polyphony> poly;  // [scene] polyphony > 0
  std::vector<std::string> warnings;
  std::vector<float> colourById;
  std::vector<LinkGroup> linkGroups;
  std::unique_ptr<EditMailbox> mailbox;
  const ScenePlayer* owner = nullptr;
  struct Timed {
    SceneCommand command;
    std::int64_t atSample = 0;
  };
  std::array<Timed, kMaxTimed> timed{};
  int timedCount = 0;
  bool applyingTimed = false;
  std::uint64_t timedOverflow = 0;
  std::function<void(const ScenePlayer&)> observer;
  std::int64_t observeEvery = 1;

  static constexpr std::size_t kSwitchableRows = std::size_t{1} << 16;
  static constexpr int kMaxSubsteps = 64;
  std::uint64_t refused[kRefusals] = {};       // audio thread, by Refusal
  std::atomic<std::uint64_t> refusedEdits{0};  // control thread: Refusal::kPolyEdit
  std::atomic<std::uint64_t> refusedGets{0};   // control thread: Refusal::kPolyGet
  std::int64_t sampleClock = 0;
  std::int64_t ticks = 0;
  std::uint64_t ticksBatched = 0;
  size_t nextGesture = 0;
  std::uint64_t sanitised = 0, midiEvents = 0;
};

ScenePlayer::ScenePlayer(std::shared_ptr<const Scene> scene, double sampleRate, int maxBlockFrames)
    : impl_(std::make_unique<Impl>(std::move(scene), sampleRate, maxBlockFrames)) {
  impl_->owner = this;
}

ScenePlayer::~ScenePlayer() = default;

SceneEdit* ScenePlayer::PrepareEdit(const std::string& message) {
  MsdMessage parsed;
  try {
    parsed = ParseMsdText(message, impl_->def.dims);
  } catch (const ScriptError& err) {
    throw ScriptError(std::string("edit: ") + err.what());
  }
  return PrepareMessage(parsed);
}

namespace {
// The msd messages a [scene] polyphony scene's copies play (ScenePlayer::PrepareMessage).
bool PolyphonyTakes(MsdVerb verb) {
  switch (verb) {
    case MsdVerb::kForce:
    case MsdVerb::kPosition:
    case MsdVerb::kSpeed:
    case MsdVerb::kSetStiffness:
    case MsdVerb::kSetDamping:
    case MsdVerb::kSetRestLength:
      return true;
    default:
      return false;
  }
}
}  // namespace

const char* RefusalText(Refusal r) {
  switch (r) {
    case Refusal::kIntegrator:
      return "integrator out of range or the model too large to switch";
    case Refusal::kPolyTickRate:
      return "tick rate: a polyphonic scene ticks every sample";
    case Refusal::kPolyIntegrator:
      return "integrator: a polyphonic scene's copies keep theirs";
    case Refusal::kPolyBang:
      return "bang: a polyphonic scene follows the audio clock";
    case Refusal::kPolyTonic:
      return "tonic: a polyphonic scene has no scale voice";
    case Refusal::kPolyEdit:
      return "edit: a polyphonic scene's copies take only force, position, speed, K, D, L0";
    case Refusal::kPolyGet:
      return "get: a polyphonic scene's copies answer their masses one by one only";
    case Refusal::kCount:
      break;
  }
  return "";
}

SceneEdit* ScenePlayer::PrepareMessage(const MsdMessage& message) {
  Impl& p = *impl_;
  if (p.poly && !PolyphonyTakes(message.verb)) {
    p.refusedEdits.fetch_add(1, std::memory_order_relaxed);
    throw ScriptError(std::string("edit: polyphony: ") + RefusalText(Refusal::kPolyEdit) +
                      " (force, pos, speed, setK, setD, setL)");
  }
  SceneEdit* e = p.mailbox->Prepare(message, this);
  if (p.poly) p.mailbox->ResolveIds(message.target, TargetsLinks(message.verb), e->ids);
  return e;
}

std::vector<MsdOp> ScenePlayer::ResolveAnswers(const MsdMessage& message) {
  if (const std::string why = GetRefusal(message); !why.empty()) throw ScriptError(why);
  return impl_->mailbox->ResolveAnswers(message);
}

std::string ScenePlayer::GetRefusal(const MsdMessage& message) {
  const bool answers = message.verb == MsdVerb::kGet || message.verb == MsdVerb::kList ||
                       message.verb == MsdVerb::kInfos;  // the flat lists and infosL: refused
  if (!impl_->poly || !answers) return "";
  const bool masses = message.selector == MsdSelector::kMassesPos ||
                      message.selector == MsdSelector::kMassesSpeeds ||
                      message.selector == MsdSelector::kMassesForces;
  const MsdGetForm f = message.form;
  if (masses && (f == MsdGetForm::kEach || f == MsdGetForm::kName || f == MsdGetForm::kNo ||
                 f == MsdGetForm::kId))
    return "";
  impl_->refusedGets.fetch_add(1, std::memory_order_relaxed);
  return std::string("get: polyphony: ") + RefusalText(Refusal::kPolyGet) +
         " (massesPos, massesSpeeds, massesForces)";
}

void ScenePlayer::CancelEdit(SceneEdit* edit) {
  impl_->mailbox->Cancel(edit);
}

int ScenePlayer::CollectEdits() {
  return impl_->mailbox->Collect();
}

std::uint64_t ScenePlayer::CopyResyncs() const {
  return impl_->mailbox->Resyncs();
}

std::uint64_t ScenePlayer::CopyRebases() const {
  return impl_->mailbox->Rebases();
}

std::size_t ScenePlayer::EditReplayLength() const {
  return impl_->mailbox->ReplayLength();
}

std::uint64_t ScenePlayer::EditsWithoutPlan() const {
  return impl_->mailbox->WithoutPlan();
}

std::size_t ScenePlayer::EditedElements() const {
  return impl_->mailbox->CopyElements();
}

std::uint64_t ScenePlayer::EditsInstalled() const {
  return impl_->mailbox->Installed();
}

std::uint64_t ScenePlayer::EditsRebuiltInPlace() const {
  return impl_->mailbox->Rebuilt();
}

bool ScenePlayer::StateAtLoadMade() const {
  return impl_->physics->StateAtLoadMade();
}

int ScenePlayer::Channels() const {
  return impl_->def.channels;
}
double ScenePlayer::SampleRate() const {
  return impl_->sampleRate;
}
int ScenePlayer::Dims() const {
  return impl_->def.dims;
}
double ScenePlayer::TickRate() const {
  return impl_->clock.RateHz();
}
SceneSnapshot ScenePlayer::MakeSnapshot() const {
  SceneSnapshot s;
  // Room for twice the masses and links at load, and at least the model's own room: an msd
  // script's masses are not in d.masses (a 100-mass script was drawn as 32).
  const auto& d = impl_->def;
  const auto& physics = *impl_->physics;
  s.Reserve(std::max<int>(2 * std::max<int>(static_cast<int>(d.masses.size()), 16),
                          static_cast<int>(physics.MassCapacity())),
            std::max<int>(2 * std::max<int>(static_cast<int>(d.links.size()), 16),
                          static_cast<int>(physics.LinkCapacity())),
            d.dims);
  Snapshot(s);
  return s;
}
void ScenePlayer::Snapshot(SceneSnapshot& out) const {
  impl_->physics->Snapshot(out, impl_->colourById);
  out.tickRate = impl_->clock.RateHz();
}
const std::vector<LinkGroup>& ScenePlayer::LinkGroups() const {
  return impl_->linkGroups;
}
void ScenePlayer::SkipGestures() {
  impl_->nextGesture = impl_->def.gestures.size();
}

const std::vector<std::string>& ScenePlayer::Warnings() const {
  return impl_->warnings;
}
double ScenePlayer::MassValue(int massId, int axis, int what) const {
  return impl_->physics->MassValue(massId, axis, what);
}
namespace {
// A polyphonic scene's answers: each mass's values read from one sounding copy instead of the
// model at rest, which the copies were made from and which is never ticked.
class CopyAnswers final : public MsdAnswerSink {
 public:
  CopyAnswers(const ModelAccess& copy, MsdAnswerSink& out) : copy_(copy), out_(out) {}
  void Answer(const MsdOp& op, int id, const std::string& name, const double* values,
              int count) override {
    const int what = op.selector == MsdSelector::kMassesPos      ? 0
                     : op.selector == MsdSelector::kMassesSpeeds ? 1
                     : op.selector == MsdSelector::kMassesForces ? 2
                                                                 : -1;
    if (what < 0 || id < 0 || count > kMaxDims) return out_.Answer(op, id, name, values, count);
    double v[kMaxDims];
    for (int a = 0; a < count; ++a) v[a] = copy_.MassValue(id, a, what);
    out_.Answer(op, id, name, v, count);
  }
  void EndOp(const MsdOp& op) override { out_.EndOp(op); }

 private:
  const ModelAccess& copy_;
  MsdAnswerSink& out_;
};
}  // namespace

void ScenePlayer::Answer(const MsdOp& op, MsdAnswerSink& sink) const noexcept {
  if (impl_->poly) {
    if (const ModelAccess* copy = impl_->poly->Newest()) {
      CopyAnswers fromCopy(*copy, sink);
      impl_->physics->Answer(op, fromCopy);
      return;
    }
  }
  impl_->physics->Answer(op, sink);
}
void ScenePlayer::SetTickObserver(std::function<void(const ScenePlayer&)> observer,
                                  std::int64_t everyTicks) {
  impl_->observer = std::move(observer);
  impl_->observeEvery = std::max<std::int64_t>(everyTicks, 1);
}

std::int64_t ScenePlayer::Ticks() const {
  return impl_->ticks;
}

void ScenePlayer::Process(std::span<const MidiMessage> midi, std::span<float> out,
                          int frames) noexcept {
  // FTZ | DAZ for the block (engine/denormals.h): the audio-rate runs tick in it without
  // reading the mode each tick (Physics::StepListening). The live callback and the plugin's
  // run() flush already; render and the tests now do alike.
  const ScopedFlushDenormals flush;
  Impl& p = *impl_;
  const int ch = p.def.channels;
  frames = std::min<int>(frames, static_cast<int>(out.size()) / ch);
  std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(frames) * ch, 0.0f);
  std::size_t next = 0;
  for (int pos = 0; pos < frames;) {
    while (next < midi.size() && static_cast<int>(midi[next].frame) <= pos) p.Midi(midi[next++]);
    const int until = next < midi.size() ? std::min<int>(frames, midi[next].frame) : frames;
    pos += p.Run(out.data(), pos, until);
  }
  while (next < midi.size()) p.Midi(midi[next++]);  // stamped past the block: apply now
  p.Finish(out.data(), frames * ch);
}

void ScenePlayer::Apply(const SceneCommand& c) noexcept {
  impl_->Apply(c);
}

void ScenePlayer::ApplyAt(const SceneCommand& c, std::int64_t atSample) noexcept {
  Impl& p = *impl_;
  if (atSample <= p.sampleClock) {
    Apply(c);  // late: at once
  } else if (p.timedCount < kMaxTimed) {
    p.timed[p.timedCount++] = Impl::Timed{c, atSample};
  } else {
    ++p.timedOverflow;
    Apply(c);
  }
}

double ScenePlayer::Descriptor(SourceKind source, int axis) const {
  return impl_->physics->Read(source, -1, -1, axis);
}

std::int64_t ScenePlayer::SampleClock() const {
  return impl_->sampleClock;
}

SceneCounters ScenePlayer::Counters() const {
  const Impl& p = *impl_;
  const MsdCounters& m = p.physics->MessageCounters();
  SceneCounters c;
  c.ticks = static_cast<std::uint64_t>(p.ticks);
  c.ticksBatched = p.ticksBatched;
  c.guardEvents = p.physics->GuardEvents();
  c.samplesSanitised = p.sanitised;
  c.midiEvents = p.midiEvents;
  for (int r = 0; r < kRefusals; ++r) c.refused[r] = p.refused[r];
  c.refused[static_cast<int>(Refusal::kPolyEdit)] += p.refusedEdits.load(std::memory_order_relaxed);
  c.refused[static_cast<int>(Refusal::kPolyGet)] += p.refusedGets.load(std::memory_order_relaxed);
  for (int r = 0; r < kRefusals; ++r) c.commandsRefused += c.refused[r];
  c.messagesApplied = m.applied;
  c.messagesMissing = m.missing;
  c.messagesNoRoom = m.noRoom;
  c.timedOverflow = p.timedOverflow;
  if (p.poly) {
    c.notesStolen = p.poly->Counters().steals;
    c.notesClamped = p.poly->Counters().clamped;
    c.firstClampedNote = p.poly->Counters().firstClamped;
    if (c.notesClamped > 0) c.clampedToNote = p.poly->PlayedNote(c.firstClampedNote);
  }
  return c;
}

IntegratorKind ScenePlayer::Integrator() const {
  return impl_->physics->Integrator();
}
int ScenePlayer::Substeps() const {
  return impl_->physics->Substeps();
}
const Polyphony* ScenePlayer::Polyphonic() const {
  return impl_->poly.get();
}
bool ScenePlayer::CanSwitchIntegrator() const {
  return impl_->physics->IntegratorScratchReserved();
}

}  // namespace msd
