// The gathered layout of a tick (issue 29), compiled per instruction set with the kernels of
// step_kernels.h (it is included at that file's end, inside its `#pragma GCC target`).
//
// Two passes instead of one scatter: (a) the link pass writes each link's force on its mass 2,
// F·d (eq. 4.11-4.17), into the link's own row of linkForce, and whether it applies into
// linkOn; no link writes a mass, so links can run across SIMD lanes and threads without
// colliding. (b) The mass pass gathers, for each mass, its links' rows in increasing link order
// (the incidence lists Model::BuildPlan compiles), -F·d as mass 1 and +F·d as mass 2, then the
// link's ground damping -D2 v (which is the mass's own speed), then, for the report's scheme,
// eq. 4.5-4.7. Those are the terms the scattering kernels add, in the same order, with the same
// operations (no FMA: the files are compiled with -ffp-contract=off), so the sums are the same
// bits at any vector width or thread count.
#pragma once

#include "engine/gather_rows3.h"

namespace msd {

// Whether an instruction set's build has the row kernel of gather_rows3.h (its tag says so).
template <typename Isa>
inline constexpr bool kRows3 = requires {
  Isa::kMaskedRows;
};

template <typename Isa>
struct GatherKernels {
  using Base = ModelKernels<Isa>;

  // The link classes of TickRows::incident (Model::BuildPlan): which rule says that a link's
  // force applies, so that each follows the kernel the scattering path gives it.
  static constexpr int kClassRun = 0;      // RunLinks: always added (F = 0 at L = 0)
  static constexpr int kClassGather = 1;   // LinearLinks: added when L > 0
  static constexpr int kClassPlain = 2;    // GeneralLinks, plain P = 1 with ground damping:
                                           // added when 0 < L < infinity
  static constexpr int kClassGeneral = 3;  // GeneralLinks, any other: GeneralTerm's answer

  // Whether a link's F·d is added (GatherRows's rule), from its class and TickRows::linkOn.
  // Branch-free: bit `on` (0, 1 or 2) of a mask per class.
  static constexpr unsigned kApplyMasks = 0b111 | 0b110 << 3 | 0b010 << 6 | 0b010 << 9;
  template <typename S>
  static bool Applies(int cls, S on) {
    return (kApplyMasks >> (3 * cls + static_cast<int>(on)) & 1u) != 0;  // classes 0-3
  }

  // The slot form: link l's F·d (t, dims values) into its two slots, -F·d on mass 1 and +F·d
  // on mass 2 (eq. 4.12; f - t is f + (-t) in IEEE arithmetic), or -0 on both when the force
  // does not apply, so the mass pass adds what GatherRows adds, in the same order.
  template <int kDim, typename S>
  static void WriteSlots(const TickRows<S>& m, int l, const S* t, bool apply) {
    const int dims = kDim > 0 ? kDim : m.dims;
    S* s1 = m.slotRows + m.slotOf[2 * static_cast<size_t>(l)];
    S* s2 = m.slotRows + m.slotOf[2 * static_cast<size_t>(l) + 1];
    for (int c = 0; c < dims; ++c) {
      s1[c] = apply ? -t[c] : S(-0.0);
      s2[c] = apply ? t[c] : S(-0.0);
    }
  }

  // (a) for links [first, first + n), n <= kTile, 1-3 axes: gathered into a tile of axis
  // rows, then every step across the tile's links, stride 1, so the compiler vectorises it
  // (square root and division are correctly rounded in every vector unit).
  static constexpr int kTile = 64;
  template <int kDim, bool kVelocity, bool kUpdatePrev, typename S>
  static void LinkTile(const TickRows<S>& m, int first, int n, const S* __restrict pos,
                       const S* __restrict vel, S invH) {
    S D[kDim][kTile], V[kDim > 0 && kVelocity ? kDim : 1][kTile];
    const int* __restrict m1 = m.m1 + first;
    const int* __restrict m2 = m.m2 + first;
    for (int j = 0; j < n; ++j) {
      const S* a = pos + static_cast<size_t>(m1[j]) * kDim;
      const S* b = pos + static_cast<size_t>(m2[j]) * kDim;
      for (int c = 0; c < kDim; ++c) D[c][j] = a[c] - b[c];
      if constexpr (kVelocity) {
        const S* va = vel + static_cast<size_t>(m1[j]) * kDim;
        const S* vb = vel + static_cast<size_t>(m2[j]) * kDim;
        for (int c = 0; c < kDim; ++c) V[c][j] = va[c] - vb[c];
      }
    }
    const S* __restrict k = m.k + first;
    const S* __restrict dmp = m.d + first;
    const S* __restrict l0 = m.l0 + first;
    S* __restrict prevL = m.prevL + first;
    S onTile[kTile];  // the slot form reads linkOn only here: it stays in the tile
    S* __restrict on = m.slotRows ? onTile : m.linkOn + first;
    S F[kTile];
    for (int j = 0; j < n; ++j) {
      S sq = 0;  // d·d in axis order (engine/sum_squares.h)
      for (int c = 0; c < kDim; ++c) sq += D[c][j] * D[c][j];
      // eq. 4.13-4.14; in 1-D sqrt(d·d) is |d| (the kernels of the scattering path take it so).
      const S L = kDim == 1 ? std::abs(D[0][j]) : std::sqrt(sq);
      const S pos1 = static_cast<S>(L > S(0));
      S dL;
      if constexpr (kVelocity) {
        S dot = 0;
        for (int c = 0; c < kDim; ++c) dot += D[c][j] * V[c][j];
        dL = dot / (L + (S(1) - pos1));
      } else {
        dL = (L - prevL[j]) * invH;  // eq. 4.10
      }
      // eq. 4.11, projected by 4.15-4.17; at L = 0 no force (pos1 = 0), without a branch.
      F[j] = pos1 * (k[j] * (L - l0[j]) + dmp[j] * dL) / (L + (S(1) - pos1));
      // 0: L = 0 (or not a number); 1: 0 < L < infinity; 2: L infinite (TickRows::linkOn).
      on[j] = pos1 * (S(2) - static_cast<S>(L < std::numeric_limits<S>::infinity()));
      if constexpr (kUpdatePrev) prevL[j] = L;
    }
    if (m.slotRows) {
      const std::uint8_t* __restrict cls = m.linkClass + first;
      const std::uint32_t* __restrict slotOf = m.slotOf + 2 * static_cast<size_t>(first);
      S* __restrict slots = m.slotRows;
      for (int j = 0; j < n; ++j) {
        const bool apply = Applies(cls[j], on[j]);
        S* s1 = slots + slotOf[2 * j];
        S* s2 = slots + slotOf[2 * j + 1];
        for (int c = 0; c < kDim; ++c) {
          const S t = F[j] * D[c][j];
          const S minus = -t;
          s1[c] = apply ? minus : S(-0.0);
          s2[c] = apply ? t : S(-0.0);
        }
      }
      return;
    }
    S* __restrict out = m.linkForce + static_cast<size_t>(first) * kDim;
    for (int j = 0; j < n; ++j)
      for (int c = 0; c < kDim; ++c) out[j * kDim + c] = F[j] * D[c][j];
  }

  // (a) for any width: one link at a time, LinearLinks's operations (SumSquares's order).
  template <int kDim, bool kVelocity, typename S>
  static void LinkRow(const TickRows<S>& m, int l, const S* pos, const S* vel, S invH,
                      bool updatePrevLength) {
    const int dims = kDim > 0 ? kDim : m.dims;
    S d[kDim > 0 ? kDim : kMaxDims];
    const S* a = pos + static_cast<size_t>(m.m1[l]) * dims;
    const S* b = pos + static_cast<size_t>(m.m2[l]) * dims;
    for (int c = 0; c < dims; ++c) d[c] = a[c] - b[c];
    const S L = kDim == 1 ? std::abs(d[0]) : std::sqrt(SumSquares(d, dims));
    const S pos1 = static_cast<S>(L > S(0));
    S dL;
    if constexpr (kVelocity) {
      const S* va = vel + static_cast<size_t>(m.m1[l]) * dims;
      const S* vb = vel + static_cast<size_t>(m.m2[l]) * dims;
      S dot = 0;
      for (int c = 0; c < dims; ++c) dot += d[c] * (va[c] - vb[c]);
      dL = dot / (L + (S(1) - pos1));
    } else {
      dL = (L - m.prevL[l]) * invH;
    }
    const S F = pos1 * (m.k[l] * (L - m.l0[l]) + m.d[l] * dL) / (L + (S(1) - pos1));
    m.linkOn[l] = pos1 * (S(2) - static_cast<S>(L < std::numeric_limits<S>::infinity()));
    S* out = m.linkForce + static_cast<size_t>(l) * dims;
    for (int c = 0; c < dims; ++c) out[c] = F * d[c];
    if (m.slotRows) WriteSlots<kDim>(m, l, out, Applies(m.linkClass[l], m.linkOn[l]));
    if (updatePrevLength) m.prevL[l] = L;
  }

  // (a) for links [first, last): the plain ones through the tile (or row) kernel, then each
  // link of class kClassGeneral (TickRows::generalLinks, sorted) through GeneralTerm, whose
  // L[n-1] the tile must not have overwritten first.
  template <int kDim, bool kVelocity, typename S>
  static void LinksOf(const TickRows<S>& m, int first, int last, const S* pos, const S* vel, S invH,
                      bool updatePrevLength) {
    const int dims = kDim > 0 ? kDim : m.dims;
    const int* general = m.generalLinks;
    const int* g = std::lower_bound(general, general + m.generalCount, first);
    const int* gEnd = std::lower_bound(g, general + m.generalCount, last);
    S kept[kTile];  // L[n-1] of the tile's general links
    for (int t0 = first; t0 < last; t0 += kTile) {
      const int n = std::min(kTile, last - t0);
      const int* gTile = g;
      int kn = 0;
      for (; g < gEnd && *g < t0 + n; ++g) kept[kn++] = m.prevL[*g];
      if constexpr (kDim >= 1 && kDim <= 3) {
        int done = 0;  // the links the row kernel took (a multiple of 4)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
        if constexpr (kRows3<Isa> && kDim == 3 && !kVelocity && std::is_same_v<S, double>) {
          if (m.slotRows) {
            done = n & ~3;
            if (updatePrevLength)
              GatherRows3::Links<true>(m, t0, done, pos, invH, kApplyMasks);
            else
              GatherRows3::Links<false>(m, t0, done, pos, invH, kApplyMasks);
          }
        }
#endif
        if (done < n) {
          if (updatePrevLength)
            LinkTile<kDim, kVelocity, true>(m, t0 + done, n - done, pos, vel, invH);
          else
            LinkTile<kDim, kVelocity, false>(m, t0 + done, n - done, pos, vel, invH);
        }
      } else {
        for (int l = t0; l < t0 + n; ++l)
          LinkRow<kDim, kVelocity>(m, l, pos, vel, invH, updatePrevLength);
      }
      for (int j = 0; j < kn; ++j) {
        const int l = gTile[j];
        m.prevL[l] = kept[j];
        const size_t side = static_cast<size_t>(
            std::lower_bound(m.sideLink, m.sideLink + m.sideCount, l) - m.sideLink);
        S* out = m.linkForce + static_cast<size_t>(l) * dims;
        const bool on = Base::template GeneralTerm<kDim, kVelocity>(m, l, side, pos, vel, invH,
                                                                    updatePrevLength, out);
        m.linkOn[l] = on ? S(1) : S(0);
        if (m.slotRows) WriteSlots<kDim>(m, l, out, on);
      }
    }
  }

  // (b) for masses [first, last): the force of each, in link order (and the messages' forces
  // first, when m.ext is set), into its row of m.force; `per` (when not null) then gets each
  // row, with the mass's index: the fused mass stage.
  template <int kDim, bool kVelocity, typename S, typename Per>
  // (prev is not __restrict: the fused stage writes x[n+1] over it, one mass after its sum.)
  static void GatherRows(const TickRows<S>& m, int first, int last, const S* __restrict pos,
                         const S* prev, const S* __restrict vel, S invH, Per&& per) {
    const int dims = kDim > 0 ? kDim : m.dims;
    const int* __restrict start = m.incidentStart;
    const std::uint32_t* __restrict incident = m.incident;
    const S* __restrict fd = m.linkForce;
    const S* __restrict on = m.linkOn;
    const S* __restrict d2 = m.d2;
    const S* __restrict ext = m.ext;
    S* __restrict force = m.force;
    for (int i = first; i < last; ++i) {
      const size_t r = static_cast<size_t>(i) * dims;
      S f[kDim > 0 ? kDim : kMaxDims];
      for (int c = 0; c < dims; ++c) f[c] = ext ? ext[r + c] : S(0);
      for (int e = start[i]; e < start[i + 1]; ++e) {
        const std::uint32_t code = incident[e];
        const int l = static_cast<int>(code >> TickRows<S>::kIncidentShift);
        const int cls = static_cast<int>(code >> 2 & 3);
        const S o = on[l];
        const bool apply = cls == kClassRun || (cls == kClassGather ? o != S(0) : o == S(1));
        const S* t = fd + static_cast<size_t>(l) * dims;
        if (apply) {
          if (code & 1)
            for (int c = 0; c < dims; ++c) f[c] += t[c];  // mass 2: +F·d (eq. 4.12)
          else
            for (int c = 0; c < dims; ++c) f[c] -= t[c];  // mass 1: -F·d
        }
        const S g = d2[l];
        if ((code & 2) && g != S(0)) {  // ground damping: -D2 v of this mass
          for (int c = 0; c < dims; ++c) {
            const S v = kVelocity ? vel[r + c] : (pos[r + c] - prev[r + c]) * invH;
            f[c] -= g * v;
          }
        }
      }
      for (int c = 0; c < dims; ++c) force[r + c] = f[c];
      per(i, r, f);
    }
  }

  // The entry points (KernelTable): the link pass for [first, last) ...
  template <typename S>
  static void LinkPass(const TickRows<S>& m, int first, int last, const S* pos, const S* vel,
                       S invH, bool updatePrevLength) {
    Base::WithWidth(m.dims, [&](auto width) {
      constexpr int kDim = decltype(width)::value;
      if (vel)
        LinksOf<kDim, true>(m, first, last, pos, vel, invH, updatePrevLength);
      else
        LinksOf<kDim, false>(m, first, last, pos, vel, invH, updatePrevLength);
    });
  }

  // ... the mass pass that only sums the forces (every scheme) ...
  template <typename S>
  static void ForcePass(const TickRows<S>& m, int first, int last, const S* pos, const S* prev,
                        const S* vel, S invH) {
    Base::WithWidth(m.dims, [&](auto width) {
      constexpr int kDim = decltype(width)::value;
      auto none = [](int, size_t, const S*) {};
      if (vel)
        GatherRows<kDim, true>(m, first, last, pos, prev, vel, invH, none);
      else
        GatherRows<kDim, false>(m, first, last, pos, prev, vel, invH, none);
    });
  }

  // ... and the one fused with the report's mass stage, in place over m.prev: x[n+1] =
  // h^2 F/M + 2 x[n] - x[n-1] (eq. 4.5-4.7), the walls, the guard's test, with
  // MsdMassRunsImpl's operations. Returns true when the guard must look.
  // (b) in the slot form, for masses [first, last), over their rows with stride 1 (the width
  // does not matter): each row's force, its kSlots slots added in order (each then followed by
  // its ground damping -D2 v, v the row's speed, where the slot has it: kGround), then the
  // report's mass stage as MsdPass's, with each mass's values on its rows. Both sides of each
  // select are computed, so the compiler may vectorise it without computing anything the
  // scalar code does not. kWalls false: every axis has the same walls (the default +-1e10),
  // and the clamp takes them as two numbers (lo, hi) instead of loading each row's.
  static constexpr int kGroundNone = 0;   // no slot has ground damping
  static constexpr int kGroundSlots = 1;  // each slot's D2 in TickRows::slotGround (0: none)
  static constexpr int kGroundRows = 2;   // one D2 for the first rowGround[r] slots of a row
  template <int kSlots, int kGround, bool kExt, bool kWalls, typename S>
  // (The rows are parameters: GCC takes __restrict as a promise of no overlap only there.)
  static bool SlotRowsLoop(size_t r0, size_t r1, size_t plane, const S* __restrict slot,
                           const S* __restrict ground, S d2, const S* __restrict ext,
                           const S* __restrict pos, const S* __restrict invMass,
                           const S* __restrict wallMin, const S* __restrict wallMax, S lo, S hi,
                           S* __restrict out, S* __restrict force, S limit, S h2, S invH) {
    using Mask = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    Mask bad = 0;
    for (size_t r = r0; r < r1; ++r) {
      S f = kExt ? ext[r] : S(0);
      const S v = (pos[r] - out[r]) * invH;                 // out: x[n-1] until x[n+1] replaces it
      const S gv = kGround == kGroundRows ? d2 * v : S(0);  // each slot's D2 v: one product
      for (int s = 0; s < kSlots; ++s) {
        f += slot[s * plane + r];
        if constexpr (kGround == kGroundSlots) {
          const S g = ground[s * plane + r];
          const S damped = f - g * v;
          f = g != S(0) ? damped : f;
        } else if constexpr (kGround == kGroundRows) {
          const S damped = f - gv;
          f = S(s) < ground[r] ? damped : f;
        }
      }
      force[r] = f;
      const S w = invMass[r];
      S x = f * (w * h2) + S(2) * pos[r] - out[r];  // eq. 4.5-4.7
      if constexpr (kWalls)
        x = std::min(std::max(x, wallMin[r]), wallMax[r]);
      else
        x = std::min(std::max(x, lo), hi);
      x = w < S(0) ? pos[r] : x;  // a fixed mass (-1) never moves
      out[r] = x;
      bad |= std::bit_cast<Mask>(std::abs(x) <= limit ? S(0) : S(1));
    }
    return bad != 0;
  }

  template <int kSlots, int kGround, bool kExt, bool kWalls, typename S>
  static bool SlotRowsPass(const TickRows<S>& m, int first, int last, S h2, S invH) {
    const size_t dims = static_cast<size_t>(m.dims);
    const S* ground = kGround == kGroundRows ? m.rowGround : m.slotGround;
    return SlotRowsLoop<kSlots, kGround, kExt, kWalls>(
        static_cast<size_t>(first) * dims, static_cast<size_t>(last) * dims, m.slotPlane,
        m.slotRows, ground, m.slotD2, m.ext, m.pos, m.rowInvMass, m.rowWallMin, m.rowWallMax,
        m.wallMin[0], m.wallMax[0], m.prev, m.force, m.guardLimit, h2, invH);
  }

  template <typename S>
  static bool SlotPass(const TickRows<S>& m, int first, int last, S h2, S invH) {
    const bool ext = m.ext != nullptr;
    using Bits = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    bool walls = false;  // the axes' walls differ: each row's
    for (int c = 1; c < m.dims; ++c)
      walls |= std::bit_cast<Bits>(m.wallMin[c]) != std::bit_cast<Bits>(m.wallMin[0]) ||
               std::bit_cast<Bits>(m.wallMax[c]) != std::bit_cast<Bits>(m.wallMax[0]);
    auto with = [&](auto slots, auto ground) {
      constexpr int kSlots = decltype(slots)::value, kGround = decltype(ground)::value;
      if (walls)
        return ext ? SlotRowsPass<kSlots, kGround, true, true>(m, first, last, h2, invH)
                   : SlotRowsPass<kSlots, kGround, false, true>(m, first, last, h2, invH);
      return ext ? SlotRowsPass<kSlots, kGround, true, false>(m, first, last, h2, invH)
                 : SlotRowsPass<kSlots, kGround, false, false>(m, first, last, h2, invH);
    };
    auto withGround = [&](auto slots) {
      if (m.rowGround) return with(slots, std::integral_constant<int, kGroundRows>{});
      if (m.slotGround) return with(slots, std::integral_constant<int, kGroundSlots>{});
      return with(slots, std::integral_constant<int, kGroundNone>{});
    };
    return m.slotCount <= 4 ? withGround(std::integral_constant<int, 4>{})
                            : withGround(std::integral_constant<int, 8>{});
  }

  template <typename S>
  static bool MsdPass(const TickRows<S>& m, int first, int last, S h2, S invH) {
    if (m.slotRows) return SlotPass(m, first, last, h2, invH);
    return Base::WithWidth(m.dims, [&](auto width) {
      constexpr int kDim = decltype(width)::value;
      using Mask = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
      const int dims = kDim > 0 ? kDim : m.dims;
      const S* pos = m.pos;
      S* out = m.prev;
      const S limit = m.guardLimit;
      Mask bad = 0;
      auto flag = [limit](S x) { return std::bit_cast<Mask>(std::abs(x) <= limit ? S(0) : S(1)); };
      auto stage = [&](int i, size_t r, const S* f) {
        if (!m.mobile[i]) {  // a fixed mass never moves
          for (int c = 0; c < dims; ++c) {
            out[r + c] = pos[r + c];
            bad |= flag(pos[r + c]);
          }
          return;
        }
        const S w = m.invMass[i] * h2;
        for (int c = 0; c < dims; ++c) {
          S x = f[c] * w + S(2) * pos[r + c] - out[r + c];
          x = std::min(std::max(x, m.wallMin[c]), m.wallMax[c]);
          out[r + c] = x;
          bad |= flag(x);
        }
      };
      GatherRows<kDim, false>(m, first, last, pos, out, static_cast<const S*>(nullptr), invH,
                              stage);
      return bad != 0;
    });
  }
};

}  // namespace msd
