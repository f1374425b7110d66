// The callback path shared by live play and `msdsynth render`: split the block at MIDI
// events and tick boundaries (so every event and tick lands on its sample), tick the model at its
// control rate, map its attributes to voice targets, render the voices.
#include "instruments/scene_player.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include "engine/denormals.h"
#include "instruments/edit_mailbox.h"
#include "instruments/exciters.h"
#include "instruments/grab_control.h"
#include "instruments/listen.h"
#include "instruments/mapping.h"
#include "instruments/physics.h"
#include "instruments/polyphony.h"
#include "instruments/scene.h"
#include "instruments/scene_edit.h"
#include "instruments/tick_clock.h"
#include "instruments/voices.h"

namespace msd {

// The player: a tick clock, the model (Physics), grabbing, the mapping, the voices and the
// edit mailbox, each a unit of its own; this ties them to the samples of a block.
struct ScenePlayer::Impl {
  Impl(std::shared_ptr<const Scene> s, double rate, int maxBlock)
      : scene(SceneAtRate(std::move(s), rate)),
        def(scene->Def()),
        sampleRate(rate),
        maxBlockFrames(maxBlock),
        physics(MakePhysics(def, scene)),  // the state at load made at its first use
        // tick_rate = "audio": a tick every sample, at this rate (SceneAtRate loaded it for it)
        clock(rate, def.tickRate, def.audioRate ? 1 : def.ticksEvery, def.externalClock),
        grab(def.dims),
        voices(def, rate, maxBlock, scene->LoadSounds(rate)),
        mics(def.listens, *physics, rate),
        // An audio-rate scene heard through its mics only takes Process's per-sample path.
        micsOnly(def.audioRate && def.voices.empty() && def.mappings.empty()),
        warnings(physics->StabilityWarnings()),
        colourById(ColourKeys(def)),
        linkGroups(LinkGroupsOf(def)) {
    voices.SetGlide(static_cast<float>(clock.TickSample(1) / sampleRate));
    // Small models keep every integrator's scratch rows, so the integrator can be switched
    // while playing (SceneCommand::SetIntegrator) without allocating.
    if (static_cast<std::size_t>(def.dims) * physics->MassCapacity() <= kSwitchableRows)
      physics->ReserveIntegratorScratch();
    mailbox = std::make_unique<EditMailbox>(*physics);  // after every reservation
    if (def.polyphony > 0) {  // [scene] polyphony: copies of the model play the notes
      poly = std::make_unique<Polyphony>(def, rate);
      warnings.push_back(poly->LoadNote());
    }
  }

  // Process's path for [scene] polyphony: each sample, its MIDI and gestures, then a tick of
  // every sounding copy heard through its own mics.
  void ProcessPolyphonic(std::span<const MidiMessage> midi, float* out, int frames) {
    const int ch = def.channels;
    std::size_t next = 0;
    for (int i = 0; i < frames; ++i) {
      while (next < midi.size() && static_cast<int>(midi[next].frame) <= i) {
        const MidiMessage& m = midi[next++];
        ++midiEvents;
        poly->Midi(m.status, m.data1, m.data2);
      }
      const auto& g = def.gestures;
      while (nextGesture < g.size() && g[nextGesture].tick <= ticks) {
        const GestureDef& e = g[nextGesture++];
        if (e.kind == GestureDef::Kind::kNote)
          poly->NoteOn(e.number, static_cast<int>(e.value));
        else if (e.kind == GestureDef::Kind::kControlChange && e.number == 64)
          poly->Sustain(e.value >= 64);
        else if (e.kind == GestureDef::Kind::kControlChange)
          poly->ControlChange(e.number, e.value);
      }
      float* frame = out + static_cast<std::size_t>(i) * ch;
      for (int c = 0; c < ch; ++c) frame[c] = 0.0f;
      poly->Frame(frame, ch);
      for (int c = 0; c < ch; ++c) {
        const float v = frame[c] * def.gain;
        frame[c] = std::isfinite(v) ? v : (++sanitised, 0.0f);
      }
      ++ticks;
      ++sampleClock;
      if (observer) observer(*owner);
    }
    while (next < midi.size()) {
      const MidiMessage& m = midi[next++];
      ++midiEvents;
      poly->Midi(m.status, m.data1, m.data2);
    }
  }

  // SceneCommand::SetTickRate: from the next tick on (TickClock::SetRate).
  void SetTickRate(double hz) {
    if (!std::isfinite(hz)) return;
    micsOnly = false;  // the clock decides from here on
    voices.SetGlide(static_cast<float>(1.0 / clock.SetRate(hz, ticks, sampleClock)));
  }

  // SceneCommand::SetIntegrator: refused (counted) when the model is too large to hold
  // every integrator's scratch rows.
  void SetIntegrator(IntegratorKind kind, int substeps) {
    if (kind > IntegratorKind::kRk4 || substeps < 1 || substeps > kMaxSubsteps ||
        !physics->IntegratorScratchReserved()) {
      ++refusedCommands;
      return;
    }
    physics->SetIntegrator(kind, substeps);
  }

  void Tick() {
    ApplyTimed();
    ApplyGestures();
    grab.BeforeStep(*physics, ticks);
    physics->BeforeTick(ticks);
    physics->Step();
    grab.AfterStep(*physics);
    MapToVoices(def.mappings, *physics, voices);
    ++ticks;
    mailbox->PublishTicks(ticks);
    clock.AfterTick(ticks, sampleClock);
    if (observer) observer(*owner);
  }

  // Timed commands due on this tick's sample, in arrival order (ScenePlayer::ApplyAt). A
  // held bang ticks from here; that tick does not re-enter.
  void ApplyTimed() {
    if (timedCount == 0 || applyingTimed) return;
    applyingTimed = true;
    int kept = 0;
    for (int i = 0; i < timedCount; ++i) {
      if (timed[i].atSample <= sampleClock)
        self->Apply(timed[i].command);
      else
        timed[kept++] = timed[i];
    }
    timedCount = kept;
    applyingTimed = false;
  }

  // Tick() for Process's per-sample path (micsOnly): no mappings to run, and the clock is
  // not consulted (a tick every sample) until a SetTickRate hands the timing back to it.
  void TickAudio() {
    ApplyTimed();
    if (nextGesture < def.gestures.size()) ApplyGestures();
    grab.BeforeStep(*physics, ticks);
    physics->BeforeTick(ticks);
    physics->Step();
    grab.AfterStep(*physics);
    ++ticks;
    mailbox->PublishTicks(ticks);
    if (observer) observer(*owner);
  }

  // How many of the next `most` audio-rate ticks (TickAudio) have nothing to do but the
  // tick itself: no timed command, gesture, grab or observer; 0 when the next one has.
  int UnattendedTicks(int most) const {
    if (timedCount > 0 || observer || !grab.Idle()) return 0;
    if (nextGesture < def.gestures.size())
      most = static_cast<int>(std::min<std::int64_t>(most, def.gestures[nextGesture].tick - ticks));
    return std::max(most, 0);
  }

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

  void Midi(const MidiMessage& m) {
    ++midiEvents;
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

  void Render(float* out, int frames) {
    const int ch = def.channels;
    std::fill(out, out + static_cast<size_t>(frames) * ch, 0.0f);
    voices.Render(out, frames, ch);
    if (!mics.Empty())  // the model as it is now, held over the frames until the next tick
      for (int i = 0; i < frames; ++i)
        mics.AddFrame(*physics, out + static_cast<size_t>(i) * ch, ch);
    const float gain = def.gain;
    for (int i = 0; i < frames * ch; ++i) {
      float v = out[i] * gain;
      if (!std::isfinite(v)) {  // never reaches the output: counted and silenced
        v = 0.0f;
        ++sanitised;
      }
      out[i] = v;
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
  bool micsOnly;
  std::unique_ptr<Polyphony> poly;  // [scene] polyphony > 0
  std::vector<std::string> warnings;
  std::vector<float> colourById;
  std::vector<LinkGroup> linkGroups;
  std::unique_ptr<EditMailbox> mailbox;
  const ScenePlayer* owner = nullptr;
  ScenePlayer* self = nullptr;
  struct Timed {
    SceneCommand command;
    std::int64_t atSample = 0;
  };
  std::array<Timed, kMaxTimed> timed{};
  int timedCount = 0;
  bool applyingTimed = false;
  std::uint64_t timedOverflow = 0;
  std::function<void(const ScenePlayer&)> observer;

  static constexpr std::size_t kSwitchableRows = std::size_t{1} << 16;
  static constexpr int kMaxSubsteps = 64;
  std::uint64_t refusedCommands = 0;
  std::int64_t sampleClock = 0;
  std::int64_t ticks = 0;
  size_t nextGesture = 0;
  std::uint64_t sanitised = 0, midiEvents = 0;
};

ScenePlayer::ScenePlayer(std::shared_ptr<const Scene> scene, double sampleRate, int maxBlockFrames)
    : impl_(std::make_unique<Impl>(std::move(scene), sampleRate, maxBlockFrames)) {
  impl_->owner = this;
  impl_->self = this;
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

SceneEdit* ScenePlayer::PrepareMessage(const MsdMessage& message) {
  return impl_->mailbox->Prepare(message, this);
}

MsdOp ScenePlayer::ResolveGet(const MsdMessage& message) {
  return impl_->mailbox->ResolveGet(message);
}

void ScenePlayer::CancelEdit(SceneEdit* edit) {
  impl_->mailbox->Cancel(edit);
}

bool ScenePlayer::SubmitEdit(const std::string& message,
                             const std::function<bool(const SceneCommand&)>& post) {
  SceneEdit* e = PrepareEdit(message);
  if (post(SceneCommand::Edit{e})) return true;
  CancelEdit(e);
  return false;
}

int ScenePlayer::CollectEdits() {
  return impl_->mailbox->Collect();
}

std::uint64_t ScenePlayer::CopyResyncs() const {
  return impl_->mailbox->Resyncs();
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
void ScenePlayer::Answer(const MsdOp& op, MsdAnswerSink& sink) const noexcept {
  impl_->physics->Answer(op, sink);
}
void ScenePlayer::SetTickObserver(std::function<void(const ScenePlayer&)> observer) {
  impl_->observer = std::move(observer);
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
  size_t next = 0;
  if (p.poly) return p.ProcessPolyphonic(midi, out.data(), frames);
  if (p.micsOnly) {  // tick_rate = "audio", mics only: each sample, its MIDI, a tick, the mics
    const float gain = p.def.gain;
    std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(frames) * ch, 0.0f);
    for (int i = 0; i < frames;) {
      while (next < midi.size() && static_cast<int>(midi[next].frame) <= i) p.Midi(midi[next++]);
      float* frame = out.data() + static_cast<size_t>(i) * ch;
      // Up to the next MIDI event, with nothing but the mics between ticks: one call.
      std::int64_t until = frames;
      if (next < midi.size()) until = std::min<std::int64_t>(until, midi[next].frame);
      const int run = p.UnattendedTicks(static_cast<int>(until - i));
      if (run > 0) {
        p.physics->StepListening(p.ticks, run, p.mics, frame, ch);
        p.ticks += run;
        p.mailbox->PublishTicks(p.ticks);
      } else {
        p.TickAudio();
        p.mics.AddFrame(*p.physics, frame, ch);
      }
      const int n = std::max(run, 1);
      for (int f = 0; f < n * ch; ++f) {
        const float v = frame[f] * gain;
        frame[f] = std::isfinite(v) ? v : (++p.sanitised, 0.0f);
      }
      p.sampleClock += n;
      i += n;
    }
    while (next < midi.size()) p.Midi(midi[next++]);
    return;
  }
  int pos = 0;
  while (pos < frames) {
    while (next < midi.size() && static_cast<int>(midi[next].frame) <= pos) p.Midi(midi[next++]);
    if (p.clock.Due(p.sampleClock)) {
      p.Tick();
      continue;
    }
    std::int64_t end = frames;
    if (next < midi.size()) end = std::min<std::int64_t>(end, midi[next].frame);
    const std::int64_t untilTick = p.clock.Until(p.sampleClock);  // no overflow
    if (untilTick < end - pos) end = pos + untilTick;
    end = std::min<std::int64_t>(end, pos + p.maxBlockFrames);
    const int n = static_cast<int>(end - pos);
    p.Render(out.data() + static_cast<size_t>(pos) * ch, n);
    p.sampleClock += n;
    pos += n;
  }
  while (next < midi.size()) p.Midi(midi[next++]);  // stamped past the block: apply now
}

void ScenePlayer::Apply(const SceneCommand& c) noexcept {
  Impl& p = *impl_;
  Physics& physics = *p.physics;
  if (const auto* cc = c.As<SceneCommand::ControlChange>()) {
    p.ControlChange(cc->cc, cc->value);
  } else if (const auto* t = c.As<SceneCommand::SetTonic>()) {
    for (size_t v = 0; v < p.def.voices.size(); ++v)
      p.voices.SetTonic(static_cast<int>(v), t->note);
  } else if (const auto* g = c.As<SceneCommand::Grab>()) {
    p.grab.Grab(physics, *g);
  } else if (const auto* m = c.As<SceneCommand::MoveGrab>()) {
    p.grab.Move(physics, *m);
  } else if (c.As<SceneCommand::Release>()) {
    p.grab.Release(physics);
  } else if (const auto* th = c.As<SceneCommand::Throw>()) {
    p.grab.Throw(physics, *th, p.clock.RateHz());
  } else if (const auto* r = c.As<SceneCommand::SetTickRate>()) {
    p.SetTickRate(r->hz);
  } else if (const auto* in = c.As<SceneCommand::SetIntegrator>()) {
    p.SetIntegrator(in->kind, in->substeps);
  } else if (const auto* ed = c.As<SceneCommand::Edit>()) {
    if (ed->edit) p.mailbox->Receive(ed->edit, this, physics, p.ticks);
  } else if (const auto* lg = c.As<SceneCommand::SetLinkGroup>()) {
    if (lg->group >= 0 && lg->group < static_cast<int>(p.linkGroups.size()) &&
        lg->param <= CcParam::kRestLength)
      for (int link : p.linkGroups[lg->group].links)
        physics.SetLinkParam(lg->param, link, lg->value);
  } else if (c.As<SceneCommand::Bang>()) {
    // One tick at the next sample; with the model's own clock, the next tick, now.
    if (p.clock.Bang(p.sampleClock)) p.Tick();
  }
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
  SceneCounters c{static_cast<std::uint64_t>(p.ticks), p.physics->GuardEvents(), p.sanitised,
                  p.midiEvents, p.refusedCommands};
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
