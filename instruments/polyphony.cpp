#include "instruments/polyphony.h"

#include <algorithm>
#include <cmath>

#include "instruments/exciters.h"

namespace msd {

namespace {
// A released copy under this level (mic output, model units times gain) for this long is
// free again: its model is back at rest to rounding, and it stops being ticked.
constexpr double kSilence = 1e-6;
constexpr int kQuietSamples = 2048;
}  // namespace

Polyphony::Polyphony(const SceneDef& def, double sampleRate)
    : def_(def),
      tuning_(AnalyseRetuning(def)),
      fadeSamples_(std::max(1, static_cast<int>(std::lround(kFadeSeconds * sampleRate)))) {
  copies_.resize(static_cast<std::size_t>(std::max(def.polyphony, 1)));
  for (Copy& c : copies_) {
    c.physics = MakePhysics(def);
    c.mics = std::make_unique<Microphones>(def.listens, *c.physics, sampleRate);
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

void Polyphony::Start(Copy& c, int note, int velocity) noexcept {
  const NoteBinding* first = BindingOf(note);
  c.physics->Reset();
  c.mics->Reset();
  c.ticks = 0;
  c.retuned = first->retune && tuning_.tuned;
  c.scale = c.retuned ? StiffnessScale(tuning_, PlayedNote(note), def_.tickRate) : 1.0;
  if (c.retuned) ApplyRetuning(tuning_, *c.physics, c.scale, 0.0);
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
      Strike(b, velocity, *c.physics);
    } else if (b.type == ExciterKind::kPluck) {
      Pluck(b, velocity, *c.physics);
    } else {
      const int axis = b.axisFromNote ? note - b.low : b.axis;
      for (int id : b.masses) c.physics->AddForce(id, axis, b.force * velocity / 127.0);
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
  if (c.retuned || tuning_.tuned) {
    const double alpha = ReleaseDamping(tuning_, c.scale, c.releaseTicks);
    ApplyRetuning(tuning_, *c.physics, c.scale, alpha);
  } else {  // untuned: no modes to damp by, so the output decays with release_s instead
    c.gainStep = std::exp(-1.0 / c.releaseTicks);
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

void Polyphony::Midi(std::uint8_t status, std::uint8_t d1, std::uint8_t d2) noexcept {
  const int kind = status & 0xF0;
  if (kind == 0x90 && d2 > 0)
    NoteOn(d1, d2);
  else if (kind == 0x80 || kind == 0x90)
    NoteOff(d1);
  else if (kind == 0xB0 && d1 == 64)
    Sustain(d2 >= 64);
}

void Polyphony::Free(Copy& c) noexcept {
  c.state = State::kFree;
  c.note = -1;
}

void Polyphony::Frame(float* frame, int channels) noexcept {
  for (Copy& c : copies_) {
    if (c.state == State::kFree) continue;
    c.physics->BeforeTick(c.ticks);
    c.physics->Step();
    ++c.ticks;
    float own[2] = {0.0f, 0.0f};
    c.mics->AddFrame(*c.physics, own, channels);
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
