// One group's tick of a WideModel (engine/wide_model.h), written once and compiled per
// instruction set (wide_step.cpp, wide_step_avx2.cpp, wide_step_avx512.cpp). Every loop over
// `j` runs across the group's lanes, stride 1, so the compiler vectorises it; per lane the
// operations and their order are those of Model<S>'s general path (engine/step_kernels.h),
// so each copy gets the bits the model would.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/wide_model.h"

namespace msd {

template <typename Isa>
struct WideKernels {
  template <int kDim, typename S>
  static bool Tick(const WideRows<S>& m) {
    constexpr int G = WideModel<S>::kGroup;
    constexpr std::size_t kRow = static_cast<std::size_t>(kDim) * G;  // one mass, all lanes
    const std::size_t rows = static_cast<std::size_t>(m.masses) * kRow;
    const S* __restrict pos = m.pos;
    S* __restrict force = m.force;
    // The tick's forces start from the messages' (zero without any), as in Model::EvalForces.
    std::copy(m.ext, m.ext + rows, force);
    for (int l = 0; l < m.links; ++l) {
      const S* __restrict a = pos + static_cast<std::size_t>(m.m1[l]) * kRow;
      const S* __restrict b = pos + static_cast<std::size_t>(m.m2[l]) * kRow;
      const S* __restrict k = m.k + static_cast<std::size_t>(l) * G;
      const S* __restrict dmp = m.d + static_cast<std::size_t>(l) * G;
      S* __restrict prevL = m.prevL + static_cast<std::size_t>(l) * G;
      const S l0 = m.l0[l], lMin = m.lMin[l], lMax = m.lMax[l];
      S fd[kDim][G];
      S F[G];
      for (int j = 0; j < G; ++j) {
        S sq = 0;  // d·d in axis order (engine/sum_squares.h)
        for (int c = 0; c < kDim; ++c) {
          const S dc = a[c * G + j] - b[c * G + j];
          fd[c][j] = dc;
          sq += dc * dc;
        }
        // eq. 4.13-4.14; in 1-D sqrt(d·d) is |d|, as the model's runs take it.
        const S L = kDim == 1 ? std::abs(fd[0][j]) : std::sqrt(sq);
        // eq. 4.10 (Te = 1) and 4.11; eq. 4.18: no force outside (Lmin, Lmax), nor at L = 0.
        const S f = (k[j] * (L - l0) + dmp[j] * (L - prevL[j])) / L;
        const bool on = (L > lMin) & (L < lMax) & (L > S(0));  // no branch: it vectorises
        F[j] = on ? f : S(0);
        prevL[j] = L;
      }
      for (int c = 0; c < kDim; ++c)
        for (int j = 0; j < G; ++j) fd[c][j] *= F[j];
      // eq. 4.12: -F·d on mass 1, +F·d on mass 2 (distinct masses: Supports checks it).
      S* __restrict fa = force + static_cast<std::size_t>(m.m1[l]) * kRow;
      for (int c = 0; c < kDim; ++c)
        for (int j = 0; j < G; ++j) fa[c * G + j] -= fd[c][j];
      S* __restrict fb = force + static_cast<std::size_t>(m.m2[l]) * kRow;
      for (int c = 0; c < kDim; ++c)
        for (int j = 0; j < G; ++j) fb[c * G + j] += fd[c][j];
    }
    // eq. 4.5-4.7 with Te = 1: x[n+1] = F/M + 2 x[n] - x[n-1], clamped to the walls, written
    // over x[n-1]; the guard's test folded in (as Model's mass runs).
    S* __restrict next = m.prev;
    const S limit = m.guardLimit;
    bool bad = false;
    for (int i = 0; i < m.masses; ++i) {
      const std::size_t r = static_cast<std::size_t>(i) * kRow;
      if (!m.mobile[i]) {
        for (std::size_t c = 0; c < kRow; ++c) {
          next[r + c] = pos[r + c];
          bad |= !(std::abs(pos[r + c]) <= limit);
        }
        continue;
      }
      const S w = m.invMass[i] * S(1);  // 1/M · h², h = 1
      for (int c = 0; c < kDim; ++c) {
        const S lo = m.wallMin[c], hi = m.wallMax[c];
        S flags[G];
        for (int j = 0; j < G; ++j) {
          const std::size_t e = r + static_cast<std::size_t>(c) * G + j;
          S x = force[e] * w + S(2) * pos[e] - next[e];
          x = std::min(std::max(x, lo), hi);
          next[e] = x;
          flags[j] = std::abs(x) <= limit ? S(0) : S(1);
        }
        S any = 0;
        for (int j = 0; j < G; ++j) any = std::max(any, flags[j]);
        bad |= any != S(0);
      }
    }
    return bad;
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
