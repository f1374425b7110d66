// Microphones on masses ([[listen]], docs/scenes.md): each output sample hears one mass's
// position (its displacement from load), speed or force on one axis, times its gain, through
// an optional one-pole DC block, summed into its channel (or all) after the voices.
#pragma once

#include <vector>

#include "instruments/physics.h"
#include "instruments/scene.h"

namespace msd {

class Microphones {
 public:
  // Reads each mic's rest position from `physics` as loaded. Off the audio thread.
  Microphones(const std::vector<ListenDef>& defs, const ModelAccess& physics, double sampleRate);
  bool Empty() const { return mics_.empty(); }
  // Forgets the DC blocks' state (a polyphonic copy put back to rest). Audio thread.
  void Reset() noexcept {
    for (Mic& m : mics_) m.lastIn = m.lastOut = 0;
  }
  // Adds every mic's sample, for the model as it is now, into one interleaved frame of
  // `channels` floats. Audio thread: no allocation.
  void AddFrame(const ModelAccess& physics, float* frame, int channels) noexcept;

 private:
  struct Mic {
    int mass, axis, what, channel;
    int index = -1;  // the mass's index in the model, a hint (Physics::MassValueAt)
    double gain, rest;
    double pole = 0;  // the DC block's e^{-2π fc / rate}; 0: none
    double lastIn = 0, lastOut = 0;
  };
  std::vector<Mic> mics_;
};

}  // namespace msd
