// [[expression]] (docs/mpe.md): a note's sources, and the value a table gives for them.
#pragma once

#include "instruments/scene/scene.h"

namespace msd {

// What a note's channel (or the note itself, for poly aftertouch) last said, normalised: bend
// -1..1 (14 bits, centre 0), pressure and slide (CC 74) 0..1, release velocity 0..1 (0 until
// the note-off). The MPE specification's defaults before any message: centre, 0, 64, 0.
struct ExpressionSources {
  double bend = 0.0;
  double pressure = 0.0;
  double slide = 64.0 / 127.0;
  double releaseVelocity = 0.0;
};

// The 14-bit pitch bend value (0..16383) as -1..1, the centre 8192 at 0.
double BendOf(int value14) noexcept;

// The table's value: t = the source on 0..1 (a bend: (b + 1) / 2), then min + t (max - min)
// (linear) or min (max / min)^t (exp). A pitch from a bend without `out`: b x bendRange.
double ExpressionValue(const ExpressionDef& e, const ExpressionSources& s,
                       double bendRange) noexcept;

}  // namespace msd
