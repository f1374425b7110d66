// The callback path shared by live play and `msdsynth render`: split the block at MIDI
// events and tick boundaries (so every event and tick lands on its sample), tick the model at its
// control rate, map its attributes to voice targets, render the voices.
#include "instruments/scene_player.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include "instruments/physics.h"
#include "instruments/scene.h"
#include "instruments/scene_edit.h"
#include "instruments/voices.h"

namespace msd {

struct ScenePlayer::Impl {
  Impl(std::shared_ptr<const Scene> s, double rate, int maxBlock)
      : scene(std::move(s)),
        def(scene->Def()),
        sampleRate(rate),
        maxBlockFrames(maxBlock),
        physics(MakePhysics(def)),
        voices(def, rate, maxBlock, scene->LoadSounds(rate)),
        warnings(physics->StabilityWarnings()) {
    voices.SetGlide(static_cast<float>(TickSample(1) / sampleRate));
    // Small models keep every integrator's scratch rows, so the integrator can be switched
    // while playing (SceneCommand::kSetIntegrator) without allocating.
    if (static_cast<std::size_t>(def.dims) * massCapacity <= kSwitchableRows)
      physics->ReserveIntegratorScratch();
    grabFrom.resize(def.dims);
    grabTo.resize(def.dims);
    point.resize(def.dims);
    hand.resize(def.dims);
    throwTo.resize(def.dims);
    BuildDisplayTables();
    if (def.externalClock) nextTickSample = kNever;
  }

  // Colour keys (fig. 5.3: red to white along the partials) and link groups, for display.
  void BuildDisplayTables() {
    int maxIndex = 0, maxId = -1;
    for (const MappingDef& m : def.mappings) maxIndex = std::max(maxIndex, m.index);
    for (const MappingDef& m : def.mappings) maxId = std::max(maxId, m.mass);
    colourById.assign(static_cast<size_t>(maxId + 1), -1.0f);
    for (const MappingDef& m : def.mappings) {
      if (m.mass < 0) continue;
      const float key = maxIndex > 0 ? static_cast<float>(m.index) / maxIndex : 0.0f;
      float& c = colourById[static_cast<size_t>(m.mass)];
      c = c < 0 ? key : std::min(c, key);
    }
    for (size_t l = 0; l < def.links.size(); ++l) {
      const LinkDef& d = def.links[l];
      auto it = std::find_if(linkGroups.begin(), linkGroups.end(),
                             [&](const LinkGroup& g) { return g.name == d.name; });
      if (it == linkGroups.end()) {
        LinkGroup g;
        g.name = d.name;
        g.stiffness = d.stiffness;
        g.damping = d.damping;
        g.restLength = d.restLength;
        g.hasRestLength = d.hasRestLength;
        linkGroups.push_back(g);
        it = linkGroups.end() - 1;
      }
      it->links.push_back(static_cast<int>(l));
    }
  }

  double TickRateHz() const { return ticksEvery > 0 ? sampleRate / ticksEvery : tickRate; }

  // SceneCommand::kSetTickRate: from the next tick on, `hz` (clamped to 1 Hz .. the sample
  // rate). The ticks keep their count; their times restart from the next tick's sample.
  void SetTickRate(double hz) {
    if (!std::isfinite(hz)) return;
    hz = std::clamp(hz, 1.0, sampleRate);
    if (def.externalClock) {  // the clock is `bang`: only the voices' glide follows
      tickRate = hz;
      voices.SetGlide(static_cast<float>(1.0 / hz));
      return;
    }
    const std::int64_t next = std::max(nextTickSample, sampleClock);
    ticksEvery = 0;
    tickRate = hz;
    tickAnchor = ticks;
    sampleAnchor = next;
    nextTickSample = TickSample(ticks);
    voices.SetGlide(static_cast<float>(1.0 / hz));
  }

  // SceneCommand::kSetIntegrator: refused (counted) when the model is too large to hold
  // every integrator's scratch rows.
  void SetIntegrator(int kind, int substeps) {
    if (kind < 0 || kind > static_cast<int>(IntegratorKind::kRk4) || substeps < 1 ||
        substeps > kMaxSubsteps || !physics->IntegratorScratchReserved()) {
      ++refusedCommands;
      return;
    }
    physics->SetIntegrator(static_cast<IntegratorKind>(kind), substeps);
  }

  // A GUI throw (SceneCommand::kThrow): one last move at the throw speed, then let go after
  // this tick's Step, so the mass keeps that speed (msd grabMass).
  void Throw() {
    if (!throwPending) return;
    throwPending = false;
    physics->MoveGrab(throwTo.data());
    releaseNext = true;
  }

  // Tick k falls on sample floor(k * rate / tickRate) (counted from the last tick-rate
  // change): the rate is held exactly over any length, and ticks span block edges.
  std::int64_t TickSample(std::int64_t k) const {
    const std::int64_t since = k - tickAnchor;
    if (ticksEvery > 0) return sampleAnchor + since * ticksEvery;
    return sampleAnchor + static_cast<std::int64_t>(
                              std::floor(static_cast<double>(since) * sampleRate / tickRate));
  }

  void Tick() {
    ApplyGestures();
    Throw();
    Drag();
    physics->BeforeTick(ticks);
    physics->Step();
    MapToVoices();
    ++ticks;
    publishedTicks.store(ticks, std::memory_order_release);
    if (def.externalClock)  // msd's clock: one tick a `bang`, each on the next sample
      nextTickSample = bangs > 0 ? (--bangs, sampleClock) : kNever;
    else
      nextTickSample = TickSample(ticks);
    if (observer) observer(*owner);
  }

  void ApplyGestures() {
    const auto& g = def.gestures;
    while (nextGesture < g.size() && g[nextGesture].tick <= ticks) {
      const GestureDef& e = g[nextGesture++];
      switch (e.kind) {
        case GestureDef::Kind::kGrab:
          physics->Grab(e.mass);
          for (int a = 0; a < def.dims; ++a) {
            grabFrom[a] = physics->MassValue(e.mass, a, 0);
            grabTo[a] = e.to[a];
          }
          dragStart = ticks;
          dragTicks = e.durationTicks;
          dragging = true;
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

  // A scripted drag moves the held mass in a straight line, then lets go: the mass keeps
  // the speed of the last tick of the drag and is thrown (msd grabMass).
  void Drag() {
    if (!dragging) return;
    const double t = std::min(1.0, static_cast<double>(ticks - dragStart + 1) / dragTicks);
    for (int a = 0; a < def.dims; ++a) point[a] = grabFrom[a] + t * (grabTo[a] - grabFrom[a]);
    physics->MoveGrab(point.data());
    if (t >= 1.0) {
      releaseNext = true;
      dragging = false;
    } else if (releaseNext) {
      releaseNext = false;
    }
  }

  void MapToVoices() {
    if (releaseNext && !dragging) {
      // The grab moved the mass on this tick's Step; let go now, so it keeps that speed.
      physics->Release();
      releaseNext = false;
    }
    for (const MappingDef& m : def.mappings) {
      double x = physics->Read(m.source, m.mass, m.link, m.axis);
      if (m.absolute) x = std::abs(x);
      double t = std::clamp((x - m.inMin) / (m.inMax - m.inMin), 0.0, 1.0);
      if (m.curve != 1.0) t = std::pow(t, m.curve);
      const double y = m.outMin + t * (m.outMax - m.outMin);
      voices.SetTarget(m.target, m.voice, m.index, static_cast<float>(y));
    }
  }

  void NoteOn(int note, int velocity) {
    for (const NoteBinding& b : def.notes) {
      if (note < b.low || note > b.high) continue;
      const int axis = b.axisFromNote ? note - b.low : b.axis;
      const double f = b.force * velocity / 127.0;
      for (int id : b.masses) physics->AddForce(id, axis, f);  // lands on the coming tick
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
  // msd messages while playing (scene_edit.h). The control thread's copy of the model
  // follows every structural change of the live one in the live order: the schedule's ops
  // up to the tick the audio thread published, and each edit at the tick the audio thread
  // stamped on it. An edit the copy ran before a scheduled structural op that the live model
  // ran first makes the copy rebuild from the state at load (Resync). Control thread only,
  // except publishedTicks and the edits' appliedAt.
  struct Pending {
    SceneEdit* edit;  // owned here until the audio thread has stamped it
    MsdProgram ops;   // a copy, for rebuilding the copy of the model
  };
  struct Logged {
    MsdProgram ops;
    std::int64_t at;  // ticks done when the live model ran it
  };
  std::unique_ptr<Physics> shadow = physics->Clone();
  const std::size_t linkCapacity = physics->LinkCapacity();
  const std::size_t massCapacity = physics->MassCapacity();
  std::vector<Pending> inFlight;
  std::vector<Logged> log;
  std::int64_t shadowTick = 0;
  std::uint64_t resyncs = 0;
  std::atomic<std::int64_t> publishedTicks{0};
  std::uint64_t editsInstalled = 0, editsRebuilt = 0;  // audio thread

  void ApplyCopyOf(const MsdProgram& ops) {
    MsdProgram copy = ops;  // the copy of the model may take (move) its new names
    shadow->Apply(copy);
  }
  // The copy of the model rebuilt from the state at load, in the live order.
  void Resync() {
    shadow = shadow->CloneAtLoad();
    for (const Logged& l : log) {
      shadow->CatchUp(l.at);
      ApplyCopyOf(l.ops);
    }
    for (const Pending& p : inFlight) {
      shadow->CatchUp(p.edit->preparedAt);
      ApplyCopyOf(p.ops);
    }
    shadow->CatchUp(shadowTick);
    ++resyncs;
  }
  // Takes in the edits the audio thread ran (in the order posted), then catches the copy up
  // with the ticks the live model has run.
  void SyncCopy() {
    bool diverged = false;
    std::size_t done = 0;
    for (; done < inFlight.size(); ++done) {
      SceneEdit* e = inFlight[done].edit;
      const std::int64_t at = e->appliedAt.load(std::memory_order_acquire);
      if (at == -1) break;  // not run yet; nor are the ones posted after it
      if (at >= 0) {
        diverged |= shadow->ScheduleChangesStructure(e->preparedAt, at);
        log.push_back({std::move(inFlight[done].ops), at});
      } else {
        diverged = true;  // not run on this player (kNotRun): the copy must forget it
      }
      delete e;
    }
    inFlight.erase(inFlight.begin(), inFlight.begin() + static_cast<std::ptrdiff_t>(done));
    shadowTick = std::max(shadowTick, publishedTicks.load(std::memory_order_acquire));
    if (diverged) Resync();
    shadow->CatchUp(shadowTick);
  }

  static constexpr std::int64_t kNotRun = -2;  // SceneEdit::appliedAt of a foreign edit
  static constexpr std::int64_t kNever = INT64_MAX;
  int bangs = 0;  // audio thread: bangs waiting for their tick (external clock)
  Voices voices;
  std::vector<std::string> warnings;
  const ScenePlayer* owner = nullptr;
  std::function<void(const ScenePlayer&)> observer;

  static constexpr std::size_t kSwitchableRows = std::size_t{1} << 16;
  static constexpr int kMaxSubsteps = 64;
  double tickRate = def.tickRate;  // Hz, when ticksEvery is 0
  int ticksEvery = def.ticksEvery;
  std::int64_t tickAnchor = 0, sampleAnchor = 0;  // the last tick-rate change
  std::uint64_t refusedCommands = 0;
  std::int64_t sampleClock = 0;
  std::int64_t ticks = 0;
  std::int64_t nextTickSample = 0;
  size_t nextGesture = 0;
  bool dragging = false, releaseNext = false;
  std::int64_t dragStart = 0, dragTicks = 1;
  std::vector<double> grabFrom, grabTo, point;
  std::vector<double> hand, throwTo;  // GUI grab: where the hand holds the mass, all axes
  bool throwPending = false;
  std::vector<float> colourById;
  std::vector<LinkGroup> linkGroups;
  std::uint64_t sanitised = 0, midiEvents = 0;
};

ScenePlayer::ScenePlayer(std::shared_ptr<const Scene> scene, double sampleRate, int maxBlockFrames)
    : impl_(std::make_unique<Impl>(std::move(scene), sampleRate, maxBlockFrames)) {
  impl_->owner = this;
}

ScenePlayer::~ScenePlayer() {
  // The audio thread has let go of this player, and ran every edit posted to it before it
  // did (commands and player swaps share one queue), so every packet can be freed.
  for (const auto& pending : impl_->inFlight) delete pending.edit;
}

SceneEdit* ScenePlayer::PrepareEdit(const std::string& message) {
  Impl& p = *impl_;
  p.SyncCopy();
  if (p.inFlight.size() >= static_cast<std::size_t>(kMaxEditsInFlight))
    throw ScriptError("edit: queue: " + std::to_string(kMaxEditsInFlight) +
                      " edits wait for the audio thread");
  auto e = std::make_unique<SceneEdit>();
  e->owner = this;
  try {
    p.shadow->Resolve(message, e->program);  // throws before the copy changes
  } catch (const ScriptError& err) {
    throw ScriptError(std::string("edit: ") + err.what());
  }
  MsdProgram logged = e->program;
  const MsdCounters before = p.shadow->MessageCounters();
  p.shadow->Apply(e->program);
  const MsdCounters after = p.shadow->MessageCounters();
  if (after.noRoom != before.noRoom || after.missing != before.missing) {
    p.Resync();  // the copy forgets what it did of it
    throw ScriptError(
        "edit: room: the scene's reserved room is used up (raise [model] reserve_masses or "
        "reserve_links)");
  }
  p.shadow->CompilePlan(e->plan, p.linkCapacity, p.massCapacity);
  e->preparedAt = p.shadowTick;
  p.inFlight.push_back({e.get(), std::move(logged)});
  return e.release();
}

void ScenePlayer::CancelEdit(SceneEdit* edit) {
  Impl& p = *impl_;
  auto it = std::find_if(p.inFlight.begin(), p.inFlight.end(),
                         [edit](const Impl::Pending& q) { return q.edit == edit; });
  if (it == p.inFlight.end()) return;
  p.inFlight.erase(it);
  delete edit;
  p.Resync();
}

bool ScenePlayer::SubmitEdit(const std::string& message,
                             const std::function<bool(const SceneCommand&)>& post) {
  SceneEdit* e = PrepareEdit(message);
  if (post(SceneCommand::Edit{e})) return true;
  CancelEdit(e);
  return false;
}

int ScenePlayer::CollectEdits() {
  const std::size_t before = impl_->inFlight.size();
  impl_->SyncCopy();
  return static_cast<int>(before - impl_->inFlight.size());
}

std::uint64_t ScenePlayer::CopyResyncs() const {
  return impl_->resyncs;
}

std::uint64_t ScenePlayer::EditsInstalled() const {
  return impl_->editsInstalled;
}

std::uint64_t ScenePlayer::EditsRebuiltInPlace() const {
  return impl_->editsRebuilt;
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
  return impl_->TickRateHz();
}
SceneSnapshot ScenePlayer::MakeSnapshot() const {
  SceneSnapshot s;
  // Room for twice the masses and links at load: an included script may add some.
  const auto& d = impl_->def;
  s.Reserve(2 * std::max<int>(static_cast<int>(d.masses.size()), 16),
            2 * std::max<int>(static_cast<int>(d.links.size()), 16), d.dims);
  Snapshot(s);
  return s;
}
void ScenePlayer::Snapshot(SceneSnapshot& out) const {
  impl_->physics->Snapshot(out, impl_->colourById);
  out.tickRate = impl_->TickRateHz();
}
const std::vector<LinkGroup>& ScenePlayer::LinkGroups() const {
  return impl_->linkGroups;
}
const std::vector<std::string>& ScenePlayer::Warnings() const {
  return impl_->warnings;
}
double ScenePlayer::MassValue(int massId, int axis, int what) const {
  return impl_->physics->MassValue(massId, axis, what);
}
void ScenePlayer::SetTickObserver(std::function<void(const ScenePlayer&)> observer) {
  impl_->observer = std::move(observer);
}

void ScenePlayer::Process(std::span<const MidiMessage> midi, std::span<float> out,
                          int frames) noexcept {
  Impl& p = *impl_;
  const int ch = p.def.channels;
  frames = std::min<int>(frames, static_cast<int>(out.size()) / ch);
  size_t next = 0;
  int pos = 0;
  while (pos < frames) {
    while (next < midi.size() && static_cast<int>(midi[next].frame) <= pos) p.Midi(midi[next++]);
    if (p.sampleClock >= p.nextTickSample) {
      p.Tick();
      continue;
    }
    std::int64_t end = frames;
    if (next < midi.size()) end = std::min<std::int64_t>(end, midi[next].frame);
    const std::int64_t untilTick = p.nextTickSample - p.sampleClock;  // kNever: no overflow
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
  const int dims = p.def.dims;
  // The command's point on its axes; the other axes stay where the hand holds the mass.
  auto onAxes = [&](const SceneCommand::Point& pt, const float* v, std::vector<double>& into) {
    for (int i = 0; i < 3; ++i)
      if (pt.axes[i] >= 0 && pt.axes[i] < dims) into[pt.axes[i]] = v[i];
  };
  if (const auto* cc = c.As<SceneCommand::ControlChange>()) {
    p.ControlChange(cc->cc, cc->value);
  } else if (const auto* t = c.As<SceneCommand::SetTonic>()) {
    for (size_t v = 0; v < p.def.voices.size(); ++v)
      p.voices.SetTonic(static_cast<int>(v), t->note);
  } else if (const auto* g = c.As<SceneCommand::Grab>()) {
    p.throwPending = false;
    if (g->mass >= 0) {
      for (int a = 0; a < dims; ++a) p.hand[a] = p.physics->MassValue(g->mass, a, 0);
      onAxes(g->point, g->point.at, p.hand);
      p.physics->Grab(g->mass);
      p.physics->MoveGrab(p.hand.data());
    } else {
      std::fill(p.hand.begin(), p.hand.end(), 0.0);
      onAxes(g->point, g->point.at, p.hand);
      p.physics->GrabAt(p.hand.data());
    }
  } else if (const auto* m = c.As<SceneCommand::MoveGrab>()) {
    onAxes(m->point, m->point.at, p.hand);
    p.physics->MoveGrab(p.hand.data());
  } else if (c.As<SceneCommand::Release>()) {
    p.throwPending = false;
    p.physics->Release();
  } else if (const auto* th = c.As<SceneCommand::Throw>()) {
    onAxes(th->point, th->point.at, p.hand);
    p.physics->MoveGrab(p.hand.data());
    p.throwTo = p.hand;  // same size: no allocation
    const double perTick = 1.0 / p.TickRateHz();
    for (int i = 0; i < 3; ++i)
      if (th->point.axes[i] >= 0 && th->point.axes[i] < dims)
        p.throwTo[th->point.axes[i]] += th->speed[i] * perTick;
    p.throwPending = true;
  } else if (const auto* r = c.As<SceneCommand::SetTickRate>()) {
    p.SetTickRate(r->hz);
  } else if (const auto* in = c.As<SceneCommand::SetIntegrator>()) {
    p.SetIntegrator(static_cast<int>(in->kind), in->substeps);
  } else if (const auto* ed = c.As<SceneCommand::Edit>()) {
    if (SceneEdit* e = ed->edit) {
      if (e->owner == this) {  // prepared on this player's copy of the model
        p.physics->Apply(e->program);
        e->installed = p.physics->InstallPlan(e->plan);
        ++(e->installed ? p.editsInstalled : p.editsRebuilt);
        e->appliedAt.store(p.ticks,
                           std::memory_order_release);  // the last touch: its owner frees it
      } else {
        e->appliedAt.store(Impl::kNotRun, std::memory_order_release);
      }
    }
  } else if (const auto* lg = c.As<SceneCommand::SetLinkGroup>()) {
    if (lg->group >= 0 && lg->group < static_cast<int>(p.linkGroups.size()) &&
        lg->param <= CcParam::kRestLength)
      for (int link : p.linkGroups[lg->group].links)
        p.physics->SetLinkParam(lg->param, link, lg->value);
  } else if (c.As<SceneCommand::Bang>()) {
    // One tick at the next sample; with the model's own clock, an extra one.
    if (p.nextTickSample == Impl::kNever)
      p.nextTickSample = p.sampleClock;
    else if (p.def.externalClock)
      ++p.bangs;
    else
      p.Tick();
  }
}

SceneCounters ScenePlayer::Counters() const {
  const Impl& p = *impl_;
  const MsdCounters& m = p.physics->MessageCounters();
  SceneCounters c{static_cast<std::uint64_t>(p.ticks), p.physics->GuardEvents(), p.sanitised,
                  p.midiEvents, p.refusedCommands};
  c.messagesApplied = m.applied;
  c.messagesMissing = m.missing;
  c.messagesNoRoom = m.noRoom;
  return c;
}

IntegratorKind ScenePlayer::Integrator() const {
  return impl_->physics->Integrator();
}
int ScenePlayer::Substeps() const {
  return impl_->physics->Substeps();
}
bool ScenePlayer::CanSwitchIntegrator() const {
  return impl_->physics->IntegratorScratchReserved();
}

}  // namespace msd
