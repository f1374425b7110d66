// The signed 1-D interaction of the mass-interaction tools (mi-creative's Faust mi.lib,
// mi-gen~, MIMS), LinkKind::kSigned: with x = x1 - x2 the signed difference of the two masses
// (not a length, so two masses may cross), and v = x[n] - x[n-1] its change over a tick,
//
//   F = K (x - L0) + D v   when Lmin < x < Lmax, else 0,
//
// mass 1 receiving -F and mass 2 +F. With L0 = 0 and no bounds it is mi.lib's springDamper
// (spring: D = 0; damper: K = 0); with L0 = -t and Lmin = -t it is mi.lib's collision
// (contact of threshold t: F = K (x + t) + D v while x > -t). docs/mdl.md.
//
// The non-linear kinds (no bounds, no rest length; P is their second coefficient):
// - kSignedQuadratic, mi.lib nlSpringDamper2 (.mdl nlSpring, nlSpring2):
//   F = K x + P sgn(x) x^2 + D v;
// - kSignedCubic, mi.lib nlSpringDamper3 (.mdl nlSpring3): F = K x + P x^3 + D v;
// - kSignedPluck, mi.lib nlPluck (.mdl nlPluck K scale), s = P the distance scale, t = s/10,
//   Ke = K/10: F = -(K - Ke) x + D v for |x| < t; sgn(x)(-t K) + Ke x + D v for t <= |x| < s;
//   0 beyond;
// - kSignedBow, mi.lib nlBow of type 0 (.mdl nlBow Z scale), s = P the velocity scale,
//   u = s/3, De = D/3: F = (D - De) v for |v| < u; sgn(v) u D - De v for u <= |v| < s; 0 beyond;
// - kSignedBowSmooth, mi.lib nlBow of type 1 (.mdl nlBow Z scale 1): s = P the velocity scale,
//   F = 0.63 D v exp(-4 (v/s)^2 + 1/2) (mi.lib's approximation after Bilbao);
// - kSignedConstant: F = P, a constant force: from a mass to a fixed one, gravity P on the
//   mass (mi.lib mass(m, grav): x[n+1] = 2x[n] - x[n-1] + (F - grav)/m; .mdl massG).
// - kSignedClipped, mi.lib nlSpringDamperClipped(s, c, k, z) (.mdl nlSpringDamper s c k z) and,
//   with L0 = Lmin = -t, nlCollisionClipped(s, c, k, z, t) (.mdl nlContact s c k z [t]):
//   with y = x - L0, zero unless y > Lmin - L0 (x > Lmin), and b = sqrt(k - s) / c (mi.lib's
//   tipping point, as written there):
//     c = 0:          F = s y + z v
//     s >= k:         F = k y + z v
//     |y| <= b:       F = s y + c y^3 + z v
//     else:           F = k y + (z + 0.3 k) v      (mi.lib's added damping past the clip)
//   s = K, c = P, z = D, k the upper stiffness in the ground-damping row (D2).
#pragma once

#include <cmath>

#include "engine/defs.h"

namespace msd {

template <typename S>
inline S SignedLinkForce(S x, S v, S k, S d, S l0, S lMin, S lMax) {
  if (!(x > lMin && x < lMax)) return S(0);
  return k * (x - l0) + d * v;
}

template <typename S>
inline S Signum(S x) {
  return S((x > S(0)) - (x < S(0)));
}

template <typename S>
inline S NonlinearSignedForce(LinkKind kind, S x, S v, S k, S d, S p) {
  switch (kind) {
    case LinkKind::kSignedQuadratic:
      return k * x + p * Signum(x) * (x * x) + d * v;
    case LinkKind::kSignedCubic:
      return k * x + p * (x * x * x) + d * v;
    case LinkKind::kSignedPluck: {
      const S a = x < S(0) ? -x : x, tip = p / S(10), kEnd = k / S(10);
      if (a < tip) return (k - kEnd) * -x + d * v;
      if (a < p) return Signum(x) * -tip * k + kEnd * x + d * v;
      return S(0);
    }
    case LinkKind::kSignedBow: {
      const S a = v < S(0) ? -v : v, tip = p / S(3), dEnd = d / S(3);
      if (a < tip) return (d - dEnd) * v;
      if (a < p) return Signum(v) * tip * d - dEnd * v;
      return S(0);
    }
    case LinkKind::kSignedBowSmooth: {
      const S r = v / p;
      return S(0.63) * d * v * std::exp(S(-4) * (r * r) + S(0.5));
    }
    case LinkKind::kSignedConstant:
      return p;
    default:
      return S(0);
  }
}

// kSignedClipped (above): x, v the signed difference and its change; kUp the upper stiffness.
template <typename S>
inline S ClippedSignedForce(S x, S v, S s, S c, S kUp, S z, S l0, S lMin) {
  if (!(x > lMin)) return S(0);
  const S y = x - l0;
  if (c == S(0)) return s * y + z * v;
  if (s >= kUp) return kUp * y + z * v;
  const S tip = std::sqrt(kUp - s) / c;
  if ((y < S(0) ? -y : y) <= tip) return s * y + c * (y * y * y) + z * v;
  return kUp * y + (z + S(0.3) * kUp) * v;
}

}  // namespace msd
