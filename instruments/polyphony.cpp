#include "instruments/polyphony.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "instruments/exciters.h"
#include "instruments/wide_physics.h"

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
      fadeSamples_(std::max(1, static_cast<int>(std::lround(kFadeSeconds * sampleRate)))) {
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

int Polyphony::CopyOfNote(int note) const {
  for (std::size_t i = 0; i < copies_.size(); ++i)
    if (copies_[i].note == note && copies_[i].state != State::kFree &&
        copies_[i].state != State::kFading)
      return static_cast<int>(i);
  return -1;
}

void Polyphony::ApplyLinks(Copy& c, double extra) noexcept {
  ApplyRetuning(tuning_, *c.access, c.scale, extra);
  for (std::size_t i = 0; i < restLength_.size(); ++i)
    if (!std::isnan(restLength_[i]))
      c.access->SetLinkParam(CcParam::kRestLength, tuning_.links[i], restLength_[i]);
  for (std::size_t i = 0; i < otherCount_; ++i)
    c.access->SetLinkParam(otherLinks_[i].param, otherLinks_[i].link, otherLinks_[i].value);
}

void Polyphony::Start(Copy& c, int note, int velocity) noexcept {
  const NoteBinding* first = BindingOf(note);
  if (wide_)
    wide_->ResetLane(static_cast<int>(&c - copies_.data()));
  else
    c.physics->Reset();
  c.mics->Reset();
  c.ticks = 0;
  c.retuned = first->retune && tuning_.tuned;
  c.scale = c.retuned ? StiffnessScale(tuning_, PlayedNote(note), def_.tickRate) : 1.0;
  c.extra = 0;
  if (c.retuned || linksChanged_) ApplyLinks(c, 0.0);
  c.releaseTicks = first->releaseTicks;
  c.note = note;
  c.state = State::kHeld;
  c.order = ++nextOrder_;
  c.gain = 1;
  c.gainStep = 1;
  c.quiet = 0;
  for (const NoteBinding& b : def_.notes) {
    if (note < b.low || note > b.high) continue;
    if (b.type == ExciterKind::kStrike) {
      Strike(b, velocity, *c.access);
    } else if (b.type == ExciterKind::kPluck) {
      Pluck(b, velocity, *c.access);
    } else {
      const int axis = b.axisFromNote ? note - b.low : b.axis;
      for (int id : b.masses) c.access->AddForce(id, axis, b.force * velocity / 127.0);
    }
  }
}

void Polyphony::NoteOn(int note, int velocity) noexcept {
  if (velocity <= 0) return NoteOff(note);
  if (!BindingOf(note)) return;
  ++counters_.notes;
  if (PlayedNote(note) != note) {
    ++counters_.clamped;
    if (counters_.firstClamped < 0) counters_.firstClamped = note;
  }
  // The same note again strikes its own copy again.
  if (const int same = CopyOfNote(note); same >= 0) return Start(copies_[same], note, velocity);
  for (Copy& c : copies_)
    if (c.state == State::kFree) return Start(c, note, velocity);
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

void Polyphony::NoteOff(int note) noexcept {
  for (Copy& c : copies_) {
    if (c.state == State::kFading && c.pendingNote == note) c.pendingNote = -1;
    if (c.note != note || c.state != State::kHeld) continue;
    if (pedal_)
      c.state = State::kSustained;
    else
      Release(c);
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

void Polyphony::Midi(std::uint8_t status, std::uint8_t d1, std::uint8_t d2) noexcept {
  const int kind = status & 0xF0;
  if (kind == 0x90 && d2 > 0)
    NoteOn(d1, d2);
  else if (kind == 0x80 || kind == 0x90)
    NoteOff(d1);
  else if (kind == 0xB0 && d1 == 64)
    Sustain(d2 >= 64);
  else if (kind == 0xB0)
    ControlChange(d1, d2);
  else if (kind == 0xE0)  // 14-bit pitch bend, 0..16383, to 0..127 (as ScenePlayer)
    ControlChange(kPitchBendCc, static_cast<float>((d2 << 7 | d1) * (127.0 / 16383.0)));
  else if (kind == 0xD0)  // channel pressure
    ControlChange(kAftertouchCc, d1);
  else if (kind == 0xA0)  // polyphonic pressure
    ControlChange(kAftertouchCc, d2);
}

void Polyphony::Free(Copy& c) noexcept {
  c.state = State::kFree;
  c.note = -1;
}

void Polyphony::Frame(float* frame, int channels) noexcept {
  MoveHeld();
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
        if (c.pendingNote >= 0) Start(c, c.pendingNote, c.pendingVelocity);
        c.pendingNote = -1;
      }
    } else if (c.state == State::kReleased) {
      c.quiet = level < kSilence ? c.quiet + 1 : 0;
      if (c.quiet >= kQuietSamples) Free(c);
    }
  }
}

}  // namespace msd
