#include "synth/sine_player.h"

#include <algorithm>

#include "synth/clamp.h"

namespace msd::synth {

SinePlayer::SinePlayer(int polyphony)
    : voices_(static_cast<std::size_t>(std::max(polyphony, 1))), startedAt_(voices_.size(), 0) {}

void SinePlayer::Init(float sampleRate) {
  for (SineVoice& voice : voices_) voice.Init(sampleRate);
  std::fill(startedAt_.begin(), startedAt_.end(), 0);
  noteCounter_ = 0;
}

void SinePlayer::SetEnvelope(const AdsrDef& def) {
  for (SineVoice& voice : voices_) voice.SetEnvelope(def);
}

void SinePlayer::SetGain(float gain) {
  gain_ = ClampParam(gain, 0.0f, 4.0f, 1.0f);
}

std::size_t SinePlayer::ChooseVoice(int note) const {
  const std::size_t n = voices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (voices_[i].Active() && voices_[i].Note() == note) return i;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!voices_[i].Active()) return i;
  }
  std::size_t best = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (voices_[i].Released() && (best == n || voices_[i].Level() < voices_[best].Level()))
      best = i;
  }
  if (best != n) return best;
  best = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (startedAt_[i] < startedAt_[best]) best = i;
  }
  return best;
}

void SinePlayer::NoteOn(int note, int velocity) {
  if (velocity <= 0) {
    NoteOff(note);
    return;
  }
  const std::size_t i = ChooseVoice(std::clamp(note, 0, 127));
  voices_[i].NoteOn(note, velocity);
  startedAt_[i] = ++noteCounter_;
}

void SinePlayer::NoteOff(int note) {
  const int n = std::clamp(note, 0, 127);
  for (SineVoice& voice : voices_) {
    if (voice.Note() == n && !voice.Released()) voice.NoteOff();
  }
}

void SinePlayer::AllNotesOff() {
  for (SineVoice& voice : voices_) voice.NoteOff();
}

int SinePlayer::ActiveVoices() const {
  return static_cast<int>(
      std::count_if(voices_.begin(), voices_.end(), [](const SineVoice& v) { return v.Active(); }));
}

void SinePlayer::ProcessBlock(std::span<float> out) {
  std::fill(out.begin(), out.end(), 0.0f);
  const int n = static_cast<int>(out.size());
  // Voice by voice: each sample gets its voices in the same order whatever the block size.
  for (SineVoice& voice : voices_) {
    if (voice.Active()) voice.AddBlock(out.data(), n);
  }
  for (float& s : out) s *= gain_;
}

void SinePlayer::ProcessBlock(std::span<float> left, std::span<float> right) {
  const std::size_t n = std::min(left.size(), right.size());
  ProcessBlock(left.first(n));
  std::copy(left.begin(), left.begin() + n, right.begin());
}

float SinePlayer::Process() {
  float out = 0.0f;
  ProcessBlock(std::span<float>(&out, 1));
  return out;
}

}  // namespace msd::synth
