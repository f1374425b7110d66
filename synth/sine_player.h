#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "synth/sine_voice.h"

namespace msd::synth {

// Fixed-polyphony player of SineVoices (fig. 5.7 bottom: the same MIDI file played as pure
// sines). Voices are allocated in the constructor; nothing allocates afterwards.
// Events take effect at the start of the next Process call: the caller splits its block at
// each event's sample offset, so each sounds on its own sample. Audio thread only, after
// construction.
// Voice choice on NoteOn: the voice already holding the note, else an idle voice, else the
// quietest released voice, else the oldest voice. The new note starts from the stolen
// voice's current level, so a steal never steps. Gain clamped to [0, 4], NaN -> 1.
class SinePlayer {
 public:
  explicit SinePlayer(int polyphony = 16);

  void Init(float sampleRate);
  void SetEnvelope(const AdsrDef& def);
  void SetGain(float gain);

  void NoteOn(int note, int velocity);
  void NoteOff(int note);
  void AllNotesOff();

  float Process();
  void ProcessBlock(std::span<float> out);
  // Both channels get the same (centred) signal.
  void ProcessBlock(std::span<float> left, std::span<float> right);

  int Polyphony() const { return static_cast<int>(voices_.size()); }
  int ActiveVoices() const;

 private:
  std::size_t ChooseVoice(int note) const;

  std::vector<SineVoice> voices_;
  std::vector<uint64_t> startedAt_;  // NoteOn counter per voice, for oldest-first stealing
  uint64_t noteCounter_ = 0;
  float gain_ = 1.0f;
};

}  // namespace msd::synth
