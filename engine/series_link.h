// The series spring-damper link (perspective 6.2, "liaisons ressort et amortisseur en
// série"): the Maxwell element. The link keeps the elongation e of its damper; with the
// spring's stretch x = sgn(L - L0) |L - L0|^P (eq. 4.19, as for plain links), the force is
// F = K (x - e) and the damper obeys D de/dt = F. The relaxation time is tau = D / K.
//
// e is stepped implicitly (backward Euler), so the link is stable for any K / D:
//   e[n] = (e[n-1] + (K h / D) x[n]) / (1 + K h / D),   F[n] = K (x[n] - e[n]),
// with h = 1 at the tick (eq. 4.5), 1 / substeps in a substep. docs/design.md states it.
#pragma once

namespace msd {

// e[n] from e[n-1] and x[n]; invH = 1 / h. Without a damper (D <= 0) nothing resists the
// stretch: e follows x and the link exerts no force. With 1 + K h / D <= 0 (a negative K
// of at least D / h) the implicit step has no solution either, and the same holds.
template <typename S>
inline S SeriesDamperStep(S ePrev, S x, S k, S d, S invH) {
  if (!(d > S(0))) return x;
  const S r = k / (d * invH);  // K h / D: exactly K / D at the tick (invH = 1)
  const S den = S(1) + r;
  return den > S(0) ? (ePrev + r * x) / den : x;
}

}  // namespace msd
