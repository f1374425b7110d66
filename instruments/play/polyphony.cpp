#include "instruments/play/polyphony.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "instruments/play/exciters.h"
#include "instruments/play/wide_physics.h"

namespace msd {

namespace {
// A released copy under this level (mic output, model units times gain) for this long is
// free again: its model is back at rest to rounding, and it stops being ticked.
constexpr double kSilence = 1e-6;
constexpr int kQuietSamples = 2048;
// Links outside the retuning's table that commands (link groups, msd edits) may set, beyond
// those of the [[cc]] bindings; a link past them keeps its value on the sounding copies only.
constexpr std::size_t kMoreLinks = 256;
}  // namespace

Polyphony::Polyphony(const SceneDef& def, double sampleRate, PolyphonyLayout layout)
    : def_(def),
      tuning_(AnalyseRetuning(def)),
      mpe_(def.mpe),
      glideSamples_(std::max(1, static_cast<int>(std::lround(kGlideSeconds * sampleRate)))),
      fadeSamples_(std::max(1, static_cast<int>(std::lround(kFadeSeconds * sampleRate)))) {
  for (const ExpressionDef& e : def.expressions) {
    pitchExpression_ |= e.param == ExpressionParam::kPitch;
    std::vector<int> retuned;
    for (int link : e.links) {
      linkExpression_ = true;
      const auto at = std::find(tuning_.links.begin(), tuning_.links.end(), link);
      retuned.push_back(at == tuning_.links.end() ? -1
                                                  : static_cast<int>(at - tuning_.links.begin()));
    }
    linkRetuned_.push_back(std::move(retuned));
  }
  for (const NoteBinding& b : def.notes) holdForce_ |= b.hold;
  const int n = std::max(def.polyphony, 1);
  copies_.resize(static_cast<std::size_t>(n));
  restLength_.assign(tuning_.links.size(), std::numeric_limits<double>::quiet_NaN());
  std::size_t others = 0;
  for (const CcBinding& b : def.ccs) others += b.links.size();
  otherLinks_.resize(others + kMoreLinks);  // and links set by commands and edits
  std::string why = "the layout was asked for";
  if (layout == PolyphonyLayout::kAuto) wide_ = MakePhysics(def)->MakeWide(n, &why);
  if (wide_) {
    groupLanes_ = wide_->GroupLanes();
    layoutNote_ = std::string("polyphony: ") + std::to_string(n) + " copies ticked wide (" +
                  wide_->IsaName() + ", " + std::to_string(groupLanes_) + " to a group)";
  } else {
    layoutNote_ = "polyphony: copies ticked one by one (" + why + ")";
  }
  for (int i = 0; i < n; ++i) {
    Copy& c = copies_[i];
    if (wide_) {
      c.access = &wide_->Lane(i);
    } else {
      c.physics = MakePhysics(def);
      c.access = c.physics.get();
    }
    c.mics = std::make_unique<Microphones>(def.listens, *c.access, sampleRate);
  }
}

Polyphony::~Polyphony() = default;

const NoteBinding* Polyphony::BindingOf(int note) const {
  for (const NoteBinding& b : def_.notes)
    if (note >= b.low && note <= b.high) return &b;
  return nullptr;
}

int Polyphony::PlayedNote(int note) const {
  const NoteBinding* b = BindingOf(note);
  if (b && b->retune && tuning_.tuned) return std::min(note, tuning_.highestNote);
  return note;
}

int Polyphony::Sounding() const {
  int n = 0;
  for (const Copy& c : copies_) n += c.state != State::kFree;
  return n;
}

const ModelAccess* Polyphony::Newest() const noexcept {
  const Copy* newest = nullptr;
  for (const Copy& c : copies_)
    if (c.state != State::kFree && (!newest || c.order > newest->order)) newest = &c;
  return newest ? newest->access : nullptr;
}

int Polyphony::CopyOfNote(int note) const {
  for (std::size_t i = 0; i < copies_.size(); ++i)
    if (copies_[i].note == note && copies_[i].state != State::kFree &&
        copies_[i].state != State::kFading)
      return static_cast<int>(i);
  return -1;
}

Polyphony::Copy* Polyphony::Find(int ch, int note) noexcept {
  const bool keyed = Keyed(ch);
  for (Copy& c : copies_)
    if (c.note == note && c.state != State::kFree && c.state != State::kFading &&
        (!keyed || c.channel == ch))
      return &c;
  return nullptr;
}

void Polyphony::ApplyLinks(Copy& c, double extra) noexcept {
  ApplyRetuning(tuning_, *c.access, c.scale, extra);
  for (std::size_t i = 0; i < restLength_.size(); ++i)
    if (!std::isnan(restLength_[i]))
      c.access->SetLinkParam(CcParam::kRestLength, tuning_.links[i], restLength_[i]);
  for (std::size_t i = 0; i < otherCount_; ++i)
    c.access->SetLinkParam(otherLinks_[i].param, otherLinks_[i].link, otherLinks_[i].value);
  if (linkExpression_) ApplyExpressionLinks(c);
}

// The [[expression]] values on links, over what ApplyLinks set: K as a [[cc]]'s (times the
// copy's s on a retuned link), D as given (plus a released copy's damping α·K·s on a retuned
// link, as ApplyRetuning adds it), L0 as given.
void Polyphony::ApplyExpressionLinks(Copy& c) noexcept {
  const std::size_t count = std::min<std::size_t>(def_.expressions.size(), kMaxExpressions);
  for (std::size_t e = 0; e < count; ++e) {
    const ExpressionDef& x = def_.expressions[e];
    for (std::size_t i = 0; i < x.links.size(); ++i) {
      const int t = linkRetuned_[e][i];
      const double v = c.values[e];
      if (x.param == ExpressionParam::kStiffness)
        c.access->SetLinkParam(CcParam::kStiffness, x.links[i], t >= 0 ? v * c.scale : v);
      else if (x.param == ExpressionParam::kDamping)
        c.access->SetLinkParam(CcParam::kDamping, x.links[i],
                               t >= 0 ? v + c.extra * tuning_.stiffness[t] * c.scale : v);
      else if (x.param == ExpressionParam::kRestLength)
        c.access->SetLinkParam(CcParam::kRestLength, x.links[i], v);
    }
  }
}

double Polyphony::ScaleOf(const Copy& c) const noexcept {
  if (!c.retuned) return 1.0;
  const double pitch =
      std::clamp(PlayedNote(c.note) + c.pitch, 0.0, static_cast<double>(tuning_.highestNote));
  return StiffnessScale(tuning_, pitch, def_.clock.hz);
}

// Only K and D depend on the scale: the rest lengths and the other links stay as they are.
void Polyphony::Retune(Copy& c) noexcept {
  if (!c.retuned) return;
  c.scale = ScaleOf(c);
  ApplyRetuning(tuning_, *c.access, c.scale, c.extra);
  if (linkExpression_) ApplyExpressionLinks(c);
}

void Polyphony::Express(Copy& c, bool starting) noexcept {
  const int master = mpe_.MasterOf(c.channel);
  double pitch = 0;
  if (master >= 0) {  // the zone's master bend on every note; a member's own bend by default
    pitch += masterBend_[master] * mpe_.BendRange(master);
    if (!pitchExpression_ && c.channel != master)
      pitch += c.sources.bend * mpe_.BendRange(c.channel);
  }
  bool links = false;
  constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();  // the binding's own
  c.force = c.amount = c.speed = kUnset;
  bool gainSet = false;
  // The loader allows kMaxExpressions tables; a definition built in code is held to it too.
  const std::size_t count = std::min<std::size_t>(def_.expressions.size(), kMaxExpressions);
  for (std::size_t e = 0; e < count; ++e) {
    const ExpressionDef& x = def_.expressions[e];
    const double v = ExpressionValue(x, c.sources, mpe_.BendRange(c.channel));
    links |= !x.links.empty() && v != c.values[e];
    c.values[e] = v;
    switch (x.param) {
      case ExpressionParam::kPitch:
        pitch += v;
        break;
      case ExpressionParam::kForce:
        c.force = v;
        break;
      case ExpressionParam::kAmount:
        c.amount = v;
        break;
      case ExpressionParam::kSpeed:
        c.speed = v;
        break;
      case ExpressionParam::kGain:
        if (!gainSet) c.mics->RestoreGains();
        gainSet = true;
        c.mics->SetGain(x.mic, v);
        break;
      default:
        break;
    }
  }
  if (starting) {
    c.pitch = c.pitchTarget = c.retuned ? pitch : 0.0;
    c.glideLeft = 0;
    return;  // Start retunes and sets the links
  }
  if (pitch != c.pitchTarget && c.retuned) {
    c.pitchTarget = pitch;
    c.glideLeft = glideSamples_;
    c.pitchStep = (pitch - c.pitch) / glideSamples_;
  }
  if (links) ApplyExpressionLinks(c);
}

void Polyphony::SetSource(Copy& c, ExpressionSource source, double value) noexcept {
  switch (source) {
    case ExpressionSource::kBend:
      c.sources.bend = value;
      break;
    case ExpressionSource::kPressure:
      c.sources.pressure = value;
      break;
    case ExpressionSource::kSlide:
      c.sources.slide = value;
      break;
    case ExpressionSource::kReleaseVelocity:
      c.sources.releaseVelocity = value;
      break;
  }
  Express(c, false);
}

void Polyphony::ChannelSource(int ch, ExpressionSource source, double value) noexcept {
  ExpressionSources& s = channel_[ch];
  if (source == ExpressionSource::kBend)
    s.bend = value;
  else if (source == ExpressionSource::kPressure)
    s.pressure = value, pressureSent_[ch] = true;
  else if (source == ExpressionSource::kSlide)
    s.slide = value;
  const bool master = mpe_.RoleOf(ch) == MpeZones::Role::kMaster;
  if (master && source == ExpressionSource::kBend) masterBend_[ch] = value;
  for (Copy& c : copies_) {
    if (c.state == State::kFree || c.state == State::kFading) continue;
    if (master && mpe_.MasterOf(c.channel) == ch) {
      if (source == ExpressionSource::kBend)
        Express(c, false);  // added to the notes' own bends
      else
        SetSource(c, source, value);  // the zone's pressure or slide, on every note
    } else if (c.channel == ch) {
      SetSource(c, source, value);
    }
  }
}

void Polyphony::HoldForces(Copy& c) noexcept {
  for (const NoteBinding& b : def_.notes) {
    if (!b.hold || c.note < b.low || c.note > b.high) continue;
    const double f = (std::isnan(c.force) ? b.force : c.force) * c.sources.pressure;
    const int axis = b.axisFromNote ? c.note - b.low : b.axis;
    for (int id : b.masses) c.access->AddForce(id, axis, f);
  }
}

void Polyphony::Start(Copy& c, int ch, int note, int velocity) noexcept {
  const NoteBinding* first = BindingOf(note);
  if (wide_)
    wide_->ResetLane(static_cast<int>(&c - copies_.data()));
  else
    c.physics->Reset();
  c.mics->Reset();
  c.ticks = 0;
  c.retuned = first->retune && tuning_.tuned;
  c.note = note;
  c.channel = ch;
  c.sources = channel_[ch];
  c.sources.releaseVelocity = 0;
  if (!pressureSent_[ch]) c.sources.pressure = velocity / 127.0;
  if (!def_.expressions.empty()) c.mics->RestoreGains();
  Express(c, true);
  c.scale = c.retuned ? ScaleOf(c) : 1.0;
  c.extra = 0;
  if (c.retuned || linksChanged_ || linkExpression_) ApplyLinks(c, 0.0);
  c.releaseTicks = first->releaseTicks;
  c.state = State::kHeld;
  c.order = ++nextOrder_;
  c.gain = 1;
  c.gainStep = 1;
  c.quiet = 0;
  for (const NoteBinding& b : def_.notes) {
    if (note < b.low || note > b.high) continue;
    // An [[expression]] on an exciter's value replaces the bindings' own (Express).
    if (b.type == ExciterKind::kStrike) {
      Strike(b, velocity, *c.access, std::isnan(c.speed) ? b.hammerSpeed : c.speed);
    } else if (b.type == ExciterKind::kPluck) {
      Pluck(b, velocity, *c.access, std::isnan(c.amount) ? b.amount : c.amount);
    } else if (!b.hold) {
      const int axis = b.axisFromNote ? note - b.low : b.axis;
      const double force = std::isnan(c.force) ? b.force : c.force;
      for (int id : b.masses) c.access->AddForce(id, axis, force * velocity / 127.0);
    }
  }
}

void Polyphony::NoteOn(int ch, int note, int velocity) noexcept {
  ch &= 15;
  if (velocity <= 0) return NoteOff(ch, note, 64);
  if (!BindingOf(note)) return;
  ++counters_.notes;
  if (PlayedNote(note) != note) {
    ++counters_.clamped;
    if (counters_.firstClamped < 0) counters_.firstClamped = note;
  }
  // The same note again strikes its own copy again.
  if (Copy* same = Find(ch, note)) return Start(*same, ch, note, velocity);
  for (Copy& c : copies_)
    if (c.state == State::kFree) return Start(c, ch, note, velocity);
  // Steal the oldest; when every copy is already fading, the newest note replaces the
  // pending one of the copy whose fade ends first.
  Copy* victim = nullptr;
  for (Copy& c : copies_)
    if (c.state != State::kFading && (!victim || c.order < victim->order)) victim = &c;
  if (!victim) {
    for (Copy& c : copies_)
      if (!victim || c.fadeLeft < victim->fadeLeft) victim = &c;
  } else {
    victim->state = State::kFading;
    victim->fadeLeft = fadeSamples_;
    victim->fadeFrom = victim->gain;  // an untuned release's envelope fades on from where it is
    victim->gainStep = 1;
    ++counters_.steals;
  }
  victim->pendingNote = note;
  victim->pendingVelocity = velocity;
  victim->pendingChannel = ch;
}

void Polyphony::Release(Copy& c) noexcept {
  c.state = State::kReleased;
  const double tau = ReleaseTimeConstant(c.releaseTicks);  // 20 dB in release_s
  if ((c.retuned || tuning_.tuned) && tuning_.reach >= kMinReach) {
    c.extra = ReleaseDamping(tuning_, c.scale, tau);
    ApplyLinks(c, c.extra);
  } else {
    // Untuned (no modes to damp by), or the links' dampers do not reach the lowest mode (the
    // masses move across them): the output decays with release_s instead.
    c.gainStep = std::exp(-1.0 / tau);
  }
}

void Polyphony::NoteOff(int ch, int note, int releaseVelocity) noexcept {
  ch &= 15;
  const bool keyed = Keyed(ch);
  for (Copy& c : copies_) {
    if (c.state == State::kFading && c.pendingNote == note && (!keyed || c.pendingChannel == ch))
      c.pendingNote = -1;
    if (c.note != note || c.state != State::kHeld || (keyed && c.channel != ch)) continue;
    if (pedal_)
      c.state = State::kSustained;
    else
      Release(c);
    c.sources.releaseVelocity = releaseVelocity / 127.0;
    if (!def_.expressions.empty()) Express(c, false);
  }
}

void Polyphony::Sustain(bool down) noexcept {
  pedal_ = down;
  if (down) return;
  for (Copy& c : copies_)
    if (c.state == State::kSustained) Release(c);
}

bool Polyphony::StoreLink(CcParam param, int link, double v) noexcept {
  const auto at = std::find(tuning_.links.begin(), tuning_.links.end(), link);
  if (at != tuning_.links.end()) {  // the model's link: its value before retuning
    const std::size_t i = static_cast<std::size_t>(at - tuning_.links.begin());
    if (param == CcParam::kStiffness)
      tuning_.stiffness[i] = v;
    else if (param == CcParam::kDamping)
      tuning_.damping[i] = v;
    else
      restLength_[i] = v;
    return true;
  }
  // A hammer's contact link, or any other: as given.
  std::size_t i = 0;
  while (i < otherCount_ && (otherLinks_[i].param != param || otherLinks_[i].link != link)) ++i;
  if (i == otherCount_ && otherCount_ < otherLinks_.size()) ++otherCount_;
  if (i == otherCount_) return false;
  otherLinks_[i] = {param, link, v};
  return true;
}

void Polyphony::ControlChange(int cc, double value) noexcept {
  bool any = false;
  for (const CcBinding& b : def_.ccs) {
    if (b.cc != cc || b.param == CcParam::kTonic) continue;  // a tonic needs a scale voice
    // As ScenePlayer's ControlChange: the value scaled to the binding's range.
    const double v = b.outMin + (std::clamp(static_cast<float>(value), 0.0f, 127.0f) / 127.0) *
                                    (b.outMax - b.outMin);
    for (int link : b.links) any |= StoreLink(b.param, link, v);
  }
  if (!any) return;
  linksChanged_ = true;
  for (Copy& c : copies_)
    if (c.state != State::kFree) ApplyLinks(c, c.extra);
}

void Polyphony::SetLinkParam(CcParam param, int link, double value) noexcept {
  if (param > CcParam::kRestLength) return;
  if (!StoreLink(param, link, value)) {  // no room to keep it: the sounding copies only
    for (Copy& c : copies_)
      if (c.state != State::kFree) c.access->SetLinkParam(param, link, value);
    return;
  }
  linksChanged_ = true;
  for (Copy& c : copies_)
    if (c.state != State::kFree) ApplyLinks(c, c.extra);
}

void Polyphony::AddForce(int id, int axis, double f) noexcept {
  for (Copy& c : copies_)
    if (c.state != State::kFree) c.access->AddForce(id, axis, f);
}

void Polyphony::SetPosition(int id, int axis, double x) noexcept {
  for (Copy& c : copies_)
    if (c.state != State::kFree) c.access->SetPosition(id, axis, x);
}

void Polyphony::SetSpeed(int id, int axis, double v) noexcept {
  for (Copy& c : copies_)
    if (c.state != State::kFree) c.access->SetSpeed(id, axis, v);
}

void Polyphony::Hold(int id, const float* at, const std::int8_t* axes) noexcept {
  held_ = id;
  dragTicks_ = 0;
  for (bool& a : handAxes_) a = false;
  MoveHand(at, axes);
}

void Polyphony::MoveHand(const float* at, const std::int8_t* axes) noexcept {
  for (int k = 0; k < 3; ++k) {
    if (axes[k] < 0 || axes[k] >= kMaxDims) continue;
    hand_[axes[k]] = at[k];
    handAxes_[axes[k]] = true;
  }
}

void Polyphony::LetGo(const float* speed, const std::int8_t* axes) noexcept {
  if (held_ >= 0 && speed && axes)
    for (int k = 0; k < 3; ++k)
      if (axes[k] >= 0 && axes[k] < kMaxDims) SetSpeed(held_, axes[k], speed[k]);
  held_ = -1;
  dragTicks_ = 0;
}

void Polyphony::Drag(int id, const double* to, int dims, std::int64_t ticks) noexcept {
  const Copy* first = nullptr;
  for (const Copy& c : copies_)
    if (c.state != State::kFree && !first) first = &c;
  if (!first) return;  // nothing sounds: nothing to drag
  held_ = id;
  dragDone_ = 0;
  dragTicks_ = std::max<std::int64_t>(ticks, 1);
  for (int a = 0; a < kMaxDims; ++a) {
    handAxes_[a] = a < dims;
    if (a >= dims) continue;
    dragFrom_[a] = first->access->MassValue(id, a, 0);
    dragTo_[a] = to[a];
    hand_[a] = dragFrom_[a];
  }
}

void Polyphony::MoveHeld() noexcept {
  if (held_ < 0) return;
  if (dragTicks_ > 0) {  // a scripted drag: the next point of its straight line
    const double t = static_cast<double>(++dragDone_) / static_cast<double>(dragTicks_);
    for (int a = 0; a < kMaxDims; ++a)
      if (handAxes_[a]) hand_[a] = dragFrom_[a] + (dragTo_[a] - dragFrom_[a]) * std::min(t, 1.0);
  }
  for (int a = 0; a < kMaxDims; ++a)
    if (handAxes_[a]) SetPosition(held_, a, hand_[a]);
  if (dragTicks_ > 0 && dragDone_ >= dragTicks_) LetGo();
}

// Every channel's notes, and its bend, pressure (channel or poly) and CC 74 as [[expression]]
// sources. A member channel of an MPE zone speaks for its notes only; any other channel also
// drives the [[cc]] bindings of every copy, as before MPE (a master's CCs: docs/mpe.md).
void Polyphony::Midi(std::uint8_t status, std::uint8_t d1, std::uint8_t d2) noexcept {
  const int kind = status & 0xF0, ch = status & 0x0F;
  const bool member = mpe_.RoleOf(ch) == MpeZones::Role::kMember;
  if (kind == 0x90 && d2 > 0) {
    NoteOn(ch, d1, d2);
  } else if (kind == 0x80 || kind == 0x90) {
    NoteOff(ch, d1, kind == 0x80 ? d2 : 64);
  } else if (kind == 0xB0) {
    if (mpe_.ControlChange(ch, d1, d2)) return;  // an RPN: zones and bend ranges
    if (d1 == 74) ChannelSource(ch, ExpressionSource::kSlide, d2 / 127.0);
    if (member) return;
    if (d1 == 64)
      Sustain(d2 >= 64);
    else
      ControlChange(d1, d2);
  } else if (kind == 0xE0) {  // 14-bit pitch bend; a [[cc]] takes 0..16383 as 0..127
    ChannelSource(ch, ExpressionSource::kBend, BendOf(d2 << 7 | d1));
    if (!member)
      ControlChange(kPitchBendCc, static_cast<float>((d2 << 7 | d1) * (127.0 / 16383.0)));
  } else if (kind == 0xD0) {  // channel pressure
    ChannelSource(ch, ExpressionSource::kPressure, d1 / 127.0);
    if (!member) ControlChange(kAftertouchCc, d1);
  } else if (kind == 0xA0) {  // polyphonic pressure: the key's own
    if (Copy* c = Find(ch, d1)) SetSource(*c, ExpressionSource::kPressure, d2 / 127.0);
    if (!member) ControlChange(kAftertouchCc, d2);
  }
}

void Polyphony::Free(Copy& c) noexcept {
  c.state = State::kFree;
  c.note = -1;
}

void Polyphony::Frame(float* frame, int channels) noexcept {
  MoveHeld();
  for (Copy& c : copies_) {
    if (c.state == State::kFree) continue;
    if (c.glideLeft > 0) {  // a bend's retuning: the pitch a step a sample, K·s every few
      c.pitch = --c.glideLeft == 0 ? c.pitchTarget : c.pitch + c.pitchStep;
      if (c.glideLeft % kGlideStride == 0) Retune(c);
    }
    if (holdForce_ && (c.state == State::kHeld || c.state == State::kSustained)) HoldForces(c);
  }
  if (wide_) {  // the groups with a copy sounding, in one wide tick
    std::uint64_t groups = 0;
    for (std::size_t i = 0; i < copies_.size(); ++i)
      if (copies_[i].state != State::kFree) groups |= std::uint64_t{1} << (i / groupLanes_);
    if (groups) wide_->Step(groups);
  }
  for (Copy& c : copies_) {
    if (c.state == State::kFree) continue;
    if (!wide_) {
      c.physics->BeforeTick(c.ticks);
      c.physics->Step();
    }
    ++c.ticks;
    std::array<float, kMaxChannels> own;  // this copy's frame, before its gain
    std::fill_n(own.begin(), channels, 0.0f);
    c.mics->AddFrame(*c.access, own.data(), channels);
    if (c.state == State::kFading)
      c.gain = c.fadeFrom * c.fadeLeft / fadeSamples_;  // linear, to 0 in 5 ms
    else
      c.gain *= c.gainStep;
    double level = 0;
    for (int ch = 0; ch < channels; ++ch) {
      const double v = own[ch] * c.gain;
      frame[ch] += static_cast<float>(v);
      level = std::max(level, std::abs(v));
    }
    if (c.state == State::kFading) {
      if (--c.fadeLeft <= 0) {
        Free(c);
        if (c.pendingNote >= 0) Start(c, c.pendingChannel, c.pendingNote, c.pendingVelocity);
        c.pendingNote = -1;
      }
    } else if (c.state == State::kReleased) {
      c.quiet = level < kSilence ? c.quiet + 1 : 0;
      if (c.quiet >= kQuietSamples) Free(c);
    }
  }
}

}  // namespace msd
