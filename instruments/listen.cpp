#include "instruments/listen.h"

#include <cmath>
#include <numbers>

namespace msd {

Microphones::Microphones(const std::vector<ListenDef>& defs, const ModelAccess& physics,
                         double sampleRate) {
  for (const ListenDef& d : defs) {
    Mic m{};
    m.mass = d.mass;
    m.axis = d.axis;
    m.what = static_cast<int>(d.what);  // 0 position, 1 speed, 2 force (Physics::MassValue)
    m.channel = d.channel;
    m.gain = d.gain;
    m.rest = d.what == ListenWhat::kPosition ? physics.MassValue(d.mass, d.axis, 0) : 0.0;
    if (d.dcBlockHz > 0) m.pole = std::exp(-2.0 * std::numbers::pi * d.dcBlockHz / sampleRate);
    mics_.push_back(m);
  }
}

void Microphones::AddFrame(const ModelAccess& physics, float* frame, int channels) noexcept {
  for (Mic& m : mics_) {
    double v = physics.MassValueAt(m.index, m.mass, m.axis, m.what) - m.rest;
    if (m.pole != 0) {  // y[n] = a (y[n-1] + x[n] - x[n-1]): a one-pole high-pass
      const double y = m.pole * (m.lastOut + v - m.lastIn);
      m.lastIn = v;
      m.lastOut = y;
      v = y;
    }
    const float s = static_cast<float>(v * m.gain);
    if (m.channel >= 0) {
      if (m.channel < channels) frame[m.channel] += s;
    } else {
      for (int c = 0; c < channels; ++c) frame[c] += s;
    }
  }
}

}  // namespace msd
