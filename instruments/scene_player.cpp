// The callback path shared by live play and `msdsynth render`: split the block at MIDI
// events and tick boundaries (STYLE.md 10), tick the model at its control rate, map its
// attributes to voice targets, render the voices.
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
    if (def.script) {
      std::size_t creations = 0;
      for (const MsdMessage& m : def.script->scheduled) creations += MsdMessageAllocates(m);
      if (creations > 0)
        warnings.push_back(std::to_string(creations) + " scheduled 'at' messages of " +
                           def.script->file +
                           " create masses or links, which allocates on the audio thread: fine"
                           " offline, not for live play");
    }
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
  // Structural edits (scene_edit.h): the control thread's copy of the model, the live
  // model's capacities at load, and the slots where the audio thread leaves used edits.
  std::unique_ptr<Physics> shadow = physics->Clone();
  const std::size_t linkCapacity = physics->LinkCapacity();
  const std::size_t massCapacity = physics->MassCapacity();
  std::array<std::atomic<SceneEdit*>, ScenePlayer::kMaxEditsInFlight> usedEdits{};
  int editsInFlight = 0;                               // control thread
  std::uint64_t editsInstalled = 0, editsRebuilt = 0;  // audio thread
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
  CollectEdits();
}

SceneEdit* ScenePlayer::PrepareEdit(const std::string& message) {
  Impl& p = *impl_;
  if (p.editsInFlight >= kMaxEditsInFlight) CollectEdits();
  if (p.editsInFlight >= kMaxEditsInFlight)
    throw ScriptError("edit: queue: " + std::to_string(kMaxEditsInFlight) +
                      " edits wait for the audio thread");
  auto e = std::make_unique<SceneEdit>();
  e->owner = this;
  p.shadow->ResolveEdit(message, e->ops);  // throws before the copy changes
  p.shadow->ApplyEdit(e->ops);
  for (const EditOp& op : e->ops)
    if (op.kind == EditOp::Kind::kSetLinkKind) {
      e->sideTable = p.shadow->CopySideTable();
      break;
    }
  p.shadow->CompilePlan(e->plan, p.linkCapacity, p.massCapacity);
  ++p.editsInFlight;
  return e.release();
}

int ScenePlayer::CollectEdits() {
  Impl& p = *impl_;
  int n = 0;
  for (auto& slot : p.usedEdits)
    if (SceneEdit* e = slot.exchange(nullptr, std::memory_order_acq_rel)) {
      if (e->owner == this) --p.editsInFlight;
      delete e;
      ++n;
    }
  return n;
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

void ScenePlayer::Process(std::span<const MidiMessage> midi, std::span<float> out, int frames) {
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
    end = std::min<std::int64_t>(end, pos + (p.nextTickSample - p.sampleClock));
    end = std::min<std::int64_t>(end, pos + p.maxBlockFrames);
    const int n = static_cast<int>(end - pos);
    p.Render(out.data() + static_cast<size_t>(pos) * ch, n);
    p.sampleClock += n;
    pos += n;
  }
  while (next < midi.size()) p.Midi(midi[next++]);  // stamped past the block: apply now
}

void ScenePlayer::Apply(const SceneCommand& c) {
  Impl& p = *impl_;
  const int dims = p.def.dims;
  // The command's point on its axes; the other axes stay where the hand holds the mass.
  auto onAxes = [&](const float* v, std::vector<double>& into) {
    for (int i = 0; i < 3; ++i)
      if (c.axes[i] >= 0 && c.axes[i] < dims) into[c.axes[i]] = v[i];
  };
  switch (c.kind) {
    case SceneCommand::Kind::kControlChange:
      p.ControlChange(c.cc, c.value);
      break;
    case SceneCommand::Kind::kSetTonic:
      for (size_t v = 0; v < p.def.voices.size(); ++v)
        p.voices.SetTonic(static_cast<int>(v), c.value);
      break;
    case SceneCommand::Kind::kGrab:
      p.throwPending = false;
      if (c.mass >= 0) {
        for (int a = 0; a < dims; ++a) p.hand[a] = p.physics->MassValue(c.mass, a, 0);
        onAxes(c.point, p.hand);
        p.physics->Grab(c.mass);
        p.physics->MoveGrab(p.hand.data());
      } else {
        std::fill(p.hand.begin(), p.hand.end(), 0.0);
        onAxes(c.point, p.hand);
        p.physics->GrabAt(p.hand.data());
      }
      break;
    case SceneCommand::Kind::kMoveGrab:
      onAxes(c.point, p.hand);
      p.physics->MoveGrab(p.hand.data());
      break;
    case SceneCommand::Kind::kRelease:
      p.throwPending = false;
      p.physics->Release();
      break;
    case SceneCommand::Kind::kThrow: {
      onAxes(c.point, p.hand);
      p.physics->MoveGrab(p.hand.data());
      p.throwTo = p.hand;  // same size: no allocation
      const double perTick = 1.0 / p.TickRateHz();
      for (int i = 0; i < 3; ++i)
        if (c.axes[i] >= 0 && c.axes[i] < dims) p.throwTo[c.axes[i]] += c.speed[i] * perTick;
      p.throwPending = true;
      break;
    }
    case SceneCommand::Kind::kSetTickRate:
      p.SetTickRate(c.value);
      break;
    case SceneCommand::Kind::kSetIntegrator:
      p.SetIntegrator(c.mass, c.cc);
      break;
    case SceneCommand::Kind::kEdit:
      if (SceneEdit* e = c.edit) {
        if (e->owner == this) {  // prepared on this player's copy of the model
          p.physics->ApplyEdit(e->ops, e->sideTable.get());
          e->installed = p.physics->InstallPlan(e->plan);
          ++(e->installed ? p.editsInstalled : p.editsRebuilt);
        }
        // Back to the control thread, which frees it (CollectEdits). At most
        // kMaxEditsInFlight of this player's edits are out, so a slot is free.
        for (auto& slot : p.usedEdits) {
          SceneEdit* empty = nullptr;
          if (slot.compare_exchange_strong(empty, e, std::memory_order_acq_rel)) break;
        }
      }
      break;
    case SceneCommand::Kind::kSetLinkGroup:
      if (c.mass >= 0 && c.mass < static_cast<int>(p.linkGroups.size()) &&
          c.cc <= static_cast<std::uint8_t>(CcParam::kRestLength))
        for (int link : p.linkGroups[c.mass].links)
          p.physics->SetLinkParam(static_cast<CcParam>(c.cc), link, c.value);
      break;
  }
}

SceneCounters ScenePlayer::Counters() const {
  const Impl& p = *impl_;
  return {static_cast<std::uint64_t>(p.ticks), p.physics->GuardEvents(), p.sanitised, p.midiEvents,
          p.refusedCommands};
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
