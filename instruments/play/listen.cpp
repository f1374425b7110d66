#include "instruments/play/listen.h"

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
    m.gain = m.baseGain = d.gain;
    m.rest = d.what == ListenWhat::kPosition ? physics.MassValue(d.mass, d.axis, 0) : 0.0;
    m.fade = std::exp(-1.0 / (kMicFadeSeconds * sampleRate));
    if (d.dcBlockHz > 0) m.pole = std::exp(-2.0 * std::numbers::pi * d.dcBlockHz / sampleRate);
    mics_.push_back(m);
  }
}

}  // namespace msd
