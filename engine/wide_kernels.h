// One group's tick of a WideModel (engine/wide_model.h), written once and compiled per
// instruction set (wide_step.cpp, wide_step_avx2.cpp, wide_step_avx512.cpp). Every loop over
// `j` runs across the group's lanes, stride 1, so the compiler vectorises it; per lane the
// operations and their order are those of Model<S>'s general path (engine/step_kernels.h),
// so each copy gets the bits the model would.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "engine/wide_model.h"

namespace msd {

template <typename Isa>
struct WideKernels {
  // One link on a group's lanes: a and b the rows of its masses' positions, fa and fb their
  // force rows (kDim rows of G lanes each; distinct masses, so nothing aliases: the pointers
  // are parameters, so the compiler takes their __restrict and vectorises the loop).
  // kFreshA, kFreshB: the link is the first on its mass 1 (2), whose row it then writes as
  // 0 - F·d (0 + F·d): WideRows::fresh.
  template <int kDim, bool kFreshA, bool kFreshB, typename S>
  static inline void LinkLanes(const S* __restrict a, const S* __restrict b, S* __restrict fa,
                               S* __restrict fb, const S* __restrict k, const S* __restrict dmp,
                               S* __restrict prevL, S l0, S lMin, S lMax) {
    constexpr int G = WideModel<S>::kGroup;
    for (int j = 0; j < G; ++j) {
      S d[kDim];
      S sq = 0;  // d·d in axis order (engine/sum_squares.h)
      for (int c = 0; c < kDim; ++c) {
        d[c] = a[c * G + j] - b[c * G + j];
        sq += d[c] * d[c];
      }
      // eq. 4.13-4.14; in 1-D sqrt(d·d) is |d|, as the model's runs take it.
      const S L = kDim == 1 ? std::abs(d[0]) : std::sqrt(sq);
      // eq. 4.10 (Te = 1) and 4.11; eq. 4.18: no force outside (Lmin, Lmax), nor at L = 0.
      const S f = (k[j] * (L - l0) + dmp[j] * (L - prevL[j])) / L;
      const bool on = (L > lMin) & (L < lMax) & (L > S(0));  // no branch: it vectorises
      const S F = on ? f : S(0);
      prevL[j] = L;
      for (int c = 0; c < kDim; ++c) {  // eq. 4.12: -F·d on mass 1, +F·d on mass 2
        const S fd = F * d[c];
        fa[c * G + j] = (kFreshA ? S(0) : fa[c * G + j]) - fd;
        fb[c * G + j] = (kFreshB ? S(0) : fb[c * G + j]) + fd;
      }
    }
  }

  // eq. 4.5-4.7 with Te = 1 for one mass's kDim rows of G lanes: x[n+1] = F/M + 2 x[n] -
  // x[n-1], clamped to the walls, written over x[n-1]. Returns non-zero when a lane is beyond
  // the guard's limit or not finite: the bits of 1.0 or 0.0 OR-ed, as Model's mass runs do (a
  // floating-point max or a bool does not vectorise).
  template <typename S>
  using Mask = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  template <typename S>
  static Mask<S> Flag(S x, S limit) {
    return std::bit_cast<Mask<S>>(std::abs(x) <= limit ? S(0) : S(1));
  }

  // lo and hi: the walls spread out per row and lane (WideRows::laneWallMin).
  template <int kDim, typename S>
  static inline Mask<S> MassLanes(const S* __restrict force, const S* __restrict pos,
                                  S* __restrict next, S w, const S* __restrict lo,
                                  const S* __restrict hi, S limit) {
    constexpr int G = WideModel<S>::kGroup;
    Mask<S> bad = 0;
    for (int e = 0; e < kDim * G; ++e) {
      S x = force[e] * w + S(2) * pos[e] - next[e];
      x = std::min(std::max(x, lo[e]), hi[e]);
      next[e] = x;
      bad |= Flag(x, limit);
    }
    return bad;
  }

  template <int kDim, typename S>
  static inline Mask<S> FixedLanes(const S* __restrict pos, S* __restrict next, S limit) {
    constexpr int G = WideModel<S>::kGroup;
    Mask<S> bad = 0;
    for (int e = 0; e < kDim * G; ++e) {  // a fixed mass never moves
      next[e] = pos[e];
      bad |= Flag(pos[e], limit);
    }
    return bad;
  }

  template <int kDim, typename S>
  static bool Tick(const WideRows<S>& m) {
    constexpr int G = WideModel<S>::kGroup;
    constexpr std::size_t kRow = static_cast<std::size_t>(kDim) * G;  // one mass, all lanes
    const std::size_t rows = static_cast<std::size_t>(m.masses) * kRow;
    // The tick's forces start from the messages' (zero without any), as in Model::EvalForces;
    // then every link adds to them in link order, as in Model's every path. Without messages
    // each mass's first link writes its row fresh (WideRows::fresh) instead of the copy.
    if (!m.fresh) std::copy(m.ext, m.ext + rows, m.force);
    for (int l = 0; l < m.links; ++l) {
      const std::size_t r1 = static_cast<std::size_t>(m.m1[l]) * kRow;
      const std::size_t r2 = static_cast<std::size_t>(m.m2[l]) * kRow;
      const std::size_t lanes = static_cast<std::size_t>(l) * G;
      auto link = [&](auto freshA, auto freshB) {
        LinkLanes<kDim, decltype(freshA)::value, decltype(freshB)::value>(
            m.pos + r1, m.pos + r2, m.force + r1, m.force + r2, m.k + lanes, m.d + lanes,
            m.prevL + lanes, m.l0[l], m.lMin[l], m.lMax[l]);
      };
      using No = std::false_type;
      using Yes = std::true_type;
      switch (m.fresh ? m.fresh[l] : 0) {
        case 0:
          link(No{}, No{});
          break;
        case 1:
          link(Yes{}, No{});
          break;
        case 2:
          link(No{}, Yes{});
          break;
        default:
          link(Yes{}, Yes{});
          break;
      }
    }
    Mask<S> bad = 0;  // the guard's test folded in, as in Model's mass runs
    for (int i = 0; i < m.masses; ++i) {
      const std::size_t r = static_cast<std::size_t>(i) * kRow;
      if (m.mobile[i])  // 1/M · h², h = 1
        bad |= MassLanes<kDim>(m.force + r, m.pos + r, m.prev + r, m.invMass[i] * S(1),
                               m.laneWallMin, m.laneWallMax, m.guardLimit);
      else
        bad |= FixedLanes<kDim>(m.pos + r, m.prev + r, m.guardLimit);
    }
    return bad != 0;
  }

  template <typename S>
  static WideTick<S> For(int dims) {
    switch (dims) {
      case 1:
        return &Tick<1, S>;
      case 2:
        return &Tick<2, S>;
      case 3:
        return &Tick<3, S>;
      default:
        return nullptr;
    }
  }
};

}  // namespace msd
