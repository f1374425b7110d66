// The signed 1-D interaction of the mass-interaction tools (mi-creative's Faust mi.lib,
// mi-gen~, MIMS), LinkKind::kSigned: with x = x1 - x2 the signed difference of the two masses
// (not a length, so two masses may cross), and v = x[n] - x[n-1] its change over a tick,
//
//   F = K (x - L0) + D v   when Lmin < x < Lmax, else 0,
//
// mass 1 receiving -F and mass 2 +F. With L0 = 0 and no bounds it is mi.lib's springDamper
// (spring: D = 0; damper: K = 0); with L0 = -t and Lmin = -t it is mi.lib's collision
// (contact of threshold t: F = K (x + t) + D v while x > -t). docs/mdl.md.
#pragma once

namespace msd {

template <typename S>
inline S SignedLinkForce(S x, S v, S k, S d, S l0, S lMin, S lMax) {
  if (!(x > lMin && x < lMax)) return S(0);
  return k * (x - l0) + d * v;
}

}  // namespace msd
