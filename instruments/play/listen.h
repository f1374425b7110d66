// Microphones on masses ([[listen]], docs/scenes.md): each output sample hears one mass's
// position (its displacement from load), speed or force on one axis, times its gain, through
// an optional one-pole DC block, summed into its channel (or all) after the voices.
#pragma once

#include <vector>

#include "instruments/play/physics.h"
#include "instruments/scene/scene.h"

namespace msd {

// A mic whose mass is deleted fades out with this time constant.
inline constexpr double kMicFadeSeconds = 0.005;

class Microphones {
 public:
  // Reads each mic's rest position from `physics` as loaded. Off the audio thread.
  Microphones(const std::vector<ListenDef>& defs, const ModelAccess& physics, double sampleRate);
  bool Empty() const { return mics_.empty(); }
  // Forgets the DC blocks' state (a polyphonic copy put back to rest). Audio thread.
  void Reset() noexcept {
    for (Mic& m : mics_) m.lastIn = m.lastOut = m.heard = 0;
  }
  // An [[expression]]'s gain (docs/mpe.md) on mic `mic`, or on every mic (-1); RestoreGains
  // gives them back their [[listen]] gain. Audio thread.
  void SetGain(int mic, double gain) noexcept {
    for (std::size_t i = 0; i < mics_.size(); ++i)
      if (mic < 0 || static_cast<std::size_t>(mic) == i) mics_[i].gain = gain;
  }
  void RestoreGains() noexcept {
    for (Mic& m : mics_) m.gain = m.baseGain;
  }
  // Adds every mic's sample, for the model as it is now, into one interleaved frame of
  // `channels` floats. Audio thread: no allocation.
  void AddFrame(const ModelAccess& physics, float* frame, int channels) noexcept {
    AddFrameWith([&physics](int& index, int mass, int axis,
                            int what) { return physics.MassValueAt(index, mass, axis, what); },
                 frame, channels);
  }
  // The same, reading through `read(index, mass, axis, what)` as ModelAccess::MassValueAt: a
  // caller that knows the model's type (Physics::StepListening) reads it without a virtual
  // call, once a sample.
  template <typename Read>
  void AddFrameWith(const Read& read, float* frame, int channels) noexcept {
    for (Mic& m : mics_) {
      double v = read(m.index, m.mass, m.axis, m.what);
      if (m.index < 0) {
        // The mass was deleted (a live edit): the mic falls silent smoothly from what it last
        // heard, e^(-t / 5 ms), instead of stepping to 0 - rest.
        m.heard *= m.fade;
        v = m.heard;
      } else {
        v -= m.rest;
        if (m.pole != 0) {  // y[n] = a (y[n-1] + x[n] - x[n-1]): a one-pole high-pass
          const double y = m.pole * (m.lastOut + v - m.lastIn);
          m.lastIn = v;
          m.lastOut = y;
          v = y;
        }
        m.heard = v;
      }
      const float s = static_cast<float>(v * m.gain);
      if (m.channel >= 0) {
        if (m.channel < channels) frame[m.channel] += s;
      } else {
        for (int c = 0; c < channels; ++c) frame[c] += s;
      }
    }
  }

 private:
  struct Mic {
    int mass, axis, what, channel;
    int index = -1;  // the mass's index in the model, a hint (Physics::MassValueAt)
    double gain, rest;
    double baseGain = 1;  // the [[listen]]'s gain
    double pole = 0;      // the DC block's e^{-2π fc / rate}; 0: none
    double lastIn = 0, lastOut = 0;
    double heard = 0;  // the last value heard (after the DC block), before the gain
    double fade = 0;   // a sample's factor of the fade when the mass is gone
  };
  std::vector<Mic> mics_;
};

}  // namespace msd
