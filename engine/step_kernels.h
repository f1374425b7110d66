// The kernels of a tick (links, then the report's mass stage), written once and compiled
// once per instruction set: step.cpp for the build's baseline, step_avx2.cpp for AVX2
// (engine/kernel_isa.h). Included only by those two files.
//
// Te = 1 at the tick (eq. 4.5); a substep has h = 1 / substeps, so with one substep every
// factor of h below is exactly 1 and the report's scheme is computed as written.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "engine/kernel_isa.h"
#include "engine/model.h"
#include "engine/series_link.h"
#include "engine/signed_link.h"
#include "engine/sum_squares.h"
#include "engine/tick_rows.h"

namespace msd {

template <typename Isa>
struct GatherKernels;  // engine/gather_kernels.h, included at the end

// Isa: a tag type, so each instruction set's instantiation has its own symbols.
// kDim > 0 fixes the width at compile time (1, 2, 3, 13); kDim == 0 loops over dims.
// kVelocity: damping uses dL/dt from the masses' velocities instead of L[n] - L[n-1].
template <typename Isa>
struct ModelKernels {
  // Calls f with the scene's width as a compile-time constant: 1, 2, 3 and the 13 of the
  // evolving scale (§5.3.2); 0 for any other width (the kernels then loop over dims).
  template <typename F>
  static decltype(auto) WithWidth(int dims, F&& f) {
    switch (dims) {
      case 1:
        return f(std::integral_constant<int, 1>{});
      case 2:
        return f(std::integral_constant<int, 2>{});
      case 3:
        return f(std::integral_constant<int, 3>{});
      case 13:
        return f(std::integral_constant<int, 13>{});
      default:
        return f(std::integral_constant<int, 0>{});
    }
  }

  // eq. 4.12 for a tile of a wide run: row j of d (n rows of `dims`) times F[j], taken from
  // mass 1 (fa, row j) and added to mass 2 (fb = fa + offset rows). For each mass the link that
  // adds to it as mass 2 comes first when offset > 0, as in the general path, so both give the
  // same sums; F·d is rounded before it is added, as there.
  template <int kDim, typename S>
  // fresh / freshHead: as RunLinks's fresh, for the body and tail rows / the head rows.
  static void AccumulateScaled(int offset, int n, int dimsIn, const S* __restrict d,
                               const S* __restrict F, S* fa, S* fb, bool fresh, bool freshHead) {
    const int dims = kDim > 0 ? kDim : dimsIn;
    if (offset > 0 && offset <= n) {  // (offset = n: no body row; a fresh run has offset 1)
      // Overlapping ends (a chain: offset 1): each force row loaded and stored once.
      for (int j = 0; j < offset; ++j) {
        const S f = F[j];
        S* out = fa + j * dims;
        for (int c = 0; c < dims; ++c) out[c] = (freshHead ? S(0) : out[c]) - f * d[j * dims + c];
      }
      for (int j = offset; j < n; ++j) {
        const S fIn = F[j - offset], fOut = F[j];
        const S* dIn = d + (j - offset) * dims;
        const S* dOut = d + j * dims;
        S* out = fa + j * dims;
        if (fresh)
          for (int c = 0; c < dims; ++c) out[c] = (S(0) + fIn * dIn[c]) - fOut * dOut[c];
        else
          for (int c = 0; c < dims; ++c) out[c] = (out[c] + fIn * dIn[c]) - fOut * dOut[c];
      }
      for (int j = n; j < n + offset; ++j) {
        const S f = F[j - offset];
        S* out = fa + j * dims;
        for (int c = 0; c < dims; ++c)
          out[c] = (fresh ? S(0) : out[c]) + f * d[(j - offset) * dims + c];
      }
      return;
    }
    for (int j = 0; j < n; ++j) {
      const S f = F[j];
      if (offset > 0) {
        for (int c = 0; c < dims; ++c) fb[j * dims + c] += f * d[j * dims + c];
      } else {
        for (int c = 0; c < dims; ++c) fa[j * dims + c] -= f * d[j * dims + c];
      }
    }
    for (int j = 0; j < n; ++j) {
      const S f = F[j];
      if (offset > 0) {
        for (int c = 0; c < dims; ++c) fa[j * dims + c] -= f * d[j * dims + c];
      } else {
        for (int c = 0; c < dims; ++c) fb[j * dims + c] += f * d[j * dims + c];
      }
    }
  }

  // dL/dt of a run's link of length L (on = L > 0 as 0 or 1, so no branch): from the masses'
  // velocities (rows `at` and `at + shift` of vel), or eq. 4.10 from the last tick's length.
  template <bool kVelocity, typename S>
  static S LengthRate(const S* d, const S* vel, size_t at, size_t shift, int dims, S L, S on,
                      S prevL, S invH) {
    if constexpr (kVelocity) {
      const S* va = vel + at;
      const S* vb = va + shift;
      S dot = 0;
      for (int c = 0; c < dims; ++c) dot += d[c] * (va[c] - vb[c]);
      return dot / (L + (S(1) - on));
    } else {
      return (L - prevL) * invH;  // eq. 4.10
    }
  }

  // A run of plain linear links (plan.cpp): link first + j joins masses base + j and
  // base + j + offset, so every access is stride 1 and the compiler vectorises it. Per tile,
  // the forces F·d go to a small buffer, then onto the masses in the order the general path
  // adds them (link order), so both paths give the same sums.
  template <int kDim, bool kVelocity, bool kUpdatePrev, typename S>
  // fresh: the run is the tick's first writer of its force rows (Model::EvalForces left them
  // unset), so it writes them instead of adding to them: 0 + F·d, the same bits.
  static void RunLinks(const TickRows<S>& m, const LinkSegment& seg, const S* __restrict pos,
                       const S* __restrict vel, S* force, S invH, bool fresh) {
    const int dims = kDim > 0 ? kDim : m.dims;
    constexpr int kTile = kDim > 0 && kDim <= 4 ? 256 : 32;
    S fd[kTile * (kDim > 0 ? kDim : kMaxDims)];
    const size_t shift = static_cast<size_t>(seg.offset) * dims;
    for (int t0 = 0; t0 < seg.count; t0 += kTile) {
      const int n = std::min(kTile, seg.count - t0);
      const size_t row = static_cast<size_t>(seg.base + t0) * dims;
      const S* __restrict a = pos + row;
      const S* __restrict b = pos + row + shift;
      const int l = seg.first + t0;
      const S* __restrict k = m.k + l;
      const S* __restrict dmp = m.d + l;
      const S* __restrict l0 = m.l0 + l;
      S* __restrict prevL = m.prevL + l;
      if constexpr (kDim == 0 || kDim > 3) {
        // Wide rows (13-D): in passes, so each pass vectorises: differences over the
        // tile's components, then lengths and F across links, then F·d.
        const int comps = n * dims;
        for (int c = 0; c < comps; ++c) fd[c] = a[c] - b[c];
        S sq[kTile], F[kTile];
        for (int j = 0; j < n; ++j) sq[j] = SumSquares(fd + j * dims, dims);
        for (int j = 0; j < n; ++j) {
          const S L = std::sqrt(sq[j]);
          const S on = static_cast<S>(L > S(0));
          const S dL =
              LengthRate<kVelocity>(fd + j * dims, vel, row + static_cast<size_t>(j) * dims, shift,
                                    dims, L, on, prevL[j], invH);
          F[j] = on * (k[j] * (L - l0[j]) + dmp[j] * dL) / (L + (S(1) - on));  // eq. 4.11
          if constexpr (kUpdatePrev) prevL[j] = L;
        }
        // F·d is formed inside the accumulation below (one pass over the rows fewer).
        AccumulateScaled<kDim>(seg.offset, n, dims, fd, F, force + row, force + row + shift, fresh,
                               fresh && t0 == 0);
        continue;
      } else {
        for (int j = 0; j < n; ++j) {
          S d[kDim > 0 ? kDim : kMaxDims];
          for (int c = 0; c < dims; ++c) d[c] = a[j * dims + c] - b[j * dims + c];
          const S sq = SumSquares(d, dims);
          // eq. 4.13-4.14; in 1-D sqrt(d·d) is |d| (exact in binary floating point).
          const S L = kDim == 1 ? std::abs(d[0]) : std::sqrt(sq);
          const S on = static_cast<S>(L > S(0));
          const S dL = LengthRate<kVelocity>(d, vel, row + static_cast<size_t>(j) * dims, shift,
                                             dims, L, on, prevL[j], invH);
          // eq. 4.11 when L > 0 (on = 1: the same operations as the general kernel), else no
          // force (on = 0). Arithmetic instead of a branch, so the loop vectorises.
          const S F = on * (k[j] * (L - l0[j]) + dmp[j] * dL) / (L + (S(1) - on));
          for (int c = 0; c < dims; ++c) fd[j * dims + c] = F * d[c];
          if constexpr (kUpdatePrev) prevL[j] = L;
        }
      }
      // eq. 4.12: -F·d on mass 1, +F·d on mass 2. For mass i the link that adds to it as
      // mass 2 (i - offset) comes before the one that subtracts as mass 1 when offset > 0.
      S* fa = force + row;  // fa and fb overlap when |offset| < n: no __restrict
      S* fb = force + row + shift;
      const int comps = n * dims;
      if (seg.offset > 0 && shift <= static_cast<size_t>(comps)) {  // (as AccumulateScaled)
        // Overlapping ends (a chain: offset 1): one pass, each force loaded and stored once.
        // Fresh rows: the first tile's head and every tile's body and tail are first
        // written here; a later tile's head was written by the tile before.
        const int sh = static_cast<int>(shift);
        if (fresh && t0 == 0)
          for (int c = 0; c < sh; ++c) fa[c] = S(0) - fd[c];
        else
          for (int c = 0; c < sh; ++c) fa[c] -= fd[c];
        if (fresh) {
          for (int c = sh; c < comps; ++c) fa[c] = (S(0) + fd[c - sh]) - fd[c];
          for (int c = comps; c < comps + sh; ++c) fa[c] = S(0) + fd[c - sh];
        } else {
          for (int c = sh; c < comps; ++c) fa[c] = (fa[c] + fd[c - sh]) - fd[c];
          for (int c = comps; c < comps + sh; ++c) fa[c] += fd[c - sh];
        }
      } else if (seg.offset > 0) {
        for (int c = 0; c < comps; ++c) fb[c] += fd[c];
        for (int c = 0; c < comps; ++c) fa[c] -= fd[c];
      } else {
        for (int c = 0; c < comps; ++c) fa[c] -= fd[c];
        for (int c = 0; c < comps; ++c) fb[c] += fd[c];
      }
    }
  }

  // Plain links with P = 1, no limits and no ground damping, any ends: eqs. 4.11-4.17.
  template <int kDim, bool kVelocity, typename S>
  static void LinearLinks(const TickRows<S>& m, int first, int last, const S* pos, const S* vel,
                          S* force, S invH, bool updatePrevLength) {
    const int dims = kDim > 0 ? kDim : m.dims;
    const int* m1 = m.m1;
    const int* m2 = m.m2;
    const S* k = m.k;
    const S* dmp = m.d;
    const S* l0 = m.l0;
    S* prevL = m.prevL;
    S d[kDim > 0 ? kDim : kMaxDims];
    for (int l = first; l < last; ++l) {
      const S* a = pos + static_cast<size_t>(m1[l]) * dims;
      const S* b = pos + static_cast<size_t>(m2[l]) * dims;
      for (int c = 0; c < dims; ++c) d[c] = a[c] - b[c];
      const S sq = SumSquares(d, dims);
      const S L = kDim == 1 ? std::abs(d[0]) : std::sqrt(sq);  // eq. 4.13-4.14
      if (L > S(0)) {
        S dL;
        if constexpr (kVelocity) {
          const S* va = vel + static_cast<size_t>(m1[l]) * dims;
          const S* vb = vel + static_cast<size_t>(m2[l]) * dims;
          S dot = 0;
          for (int c = 0; c < dims; ++c) dot += d[c] * (va[c] - vb[c]);
          dL = dot / L;
        } else {
          dL = (L - prevL[l]) * invH;  // eq. 4.10
        }
        const S F = (k[l] * (L - l0[l]) + dmp[l] * dL) / L;  // eq. 4.11, projected by 4.15-4.17
        S* fa = force + static_cast<size_t>(m1[l]) * dims;
        S* fb = force + static_cast<size_t>(m2[l]) * dims;
        for (int c = 0; c < dims; ++c) {
          fa[c] -= F * d[c];
          fb[c] += F * d[c];  // eq. 4.12
        }
      }
      if (updatePrevLength) prevL[l] = L;
    }
  }

  // One link of any kind (kinds, power P, limits, tables; not ground damping): its force on
  // mass 2, F·d (eq. 4.12), into fd (dims values; a signed link's F alone in fd[0]), and
  // whether it applies (false outside eq. 4.18's limits or at L = 0). `side` is the link's
  // row in the side table when it is not plain. Updates L[n-1] and a series link's damper.
  template <int kDim, bool kVelocity, typename S>
  static bool GeneralTerm(const TickRows<S>& m, int l, size_t side, const S* pos, const S* vel,
                          S invH, bool updatePrevLength, S* fd) {
    const int dims = kDim > 0 ? kDim : m.dims;
    S d[kDim > 0 ? kDim : kMaxDims];
    const int i1 = m.m1[l], i2 = m.m2[l];
    const size_t r1 = static_cast<size_t>(i1) * dims, r2 = static_cast<size_t>(i2) * dims;
    const S* a = pos + r1;
    const S* b = pos + r2;
    const LinkKind kind = m.kind[l];
    for (int c = 0; c < dims; ++c) d[c] = a[c] - b[c];
    if (IsSignedKind(kind)) {  // 1-D, the difference itself (engine/signed_link.h)
      const S x = d[0];
      const S v = kVelocity ? vel[r1] - vel[r2] : (x - m.prevL[l]) * invH;
      fd[0] = kind == LinkKind::kSigned
                  ? SignedLinkForce(x, v, m.k[l], m.d[l], m.l0[l], m.lMin[l], m.lMax[l])
              : kind == LinkKind::kSignedClipped
                  ? ClippedSignedForce(x, v, m.k[l], m.p[l], m.d2[l], m.d[l], m.l0[l], m.lMin[l])
                  : NonlinearSignedForce(kind, x, v, m.k[l], m.d[l], m.p[l]);
      if (updatePrevLength) m.prevL[l] = x;
      return true;
    }
    const ForceTable* table = nullptr;
    S* damper = nullptr;  // a series link's e
    if (kind != LinkKind::kPlain) {
      const S* u = m.sideDir + side * dims;  // zeros for table and series links
      table = m.sideTable[side].get();
      damper = m.sideState + side;
      S s = 0;  // component of the difference along the link's vector
      for (int c = 0; c < dims; ++c) s += d[c] * u[c];
      // d becomes the difference projected for the link's kind.
      if (kind == LinkKind::kTangential) {
        for (int c = 0; c < dims; ++c) d[c] = s * u[c];  // eq. 4.21-4.23
      } else if (kind == LinkKind::kNormal) {
        for (int c = 0; c < dims; ++c) d[c] -= s * u[c];  // eq. 4.24-4.26
      }
    }
    const S L = std::sqrt(SumSquares(d, dims));
    bool on = false;
    if (L > m.lMin[l] && L < m.lMax[l] && L > S(0)) {  // eq. 4.18: no force outside
      S dL;
      if constexpr (kVelocity) {
        S dot = 0;
        for (int c = 0; c < dims; ++c) dot += d[c] * (vel[r1 + c] - vel[r2 + c]);
        dL = dot / L;
      } else {
        dL = (L - m.prevL[l]) * invH;
      }
      const S e = L - m.l0[l];
      S spring;
      if (kind == LinkKind::kSeries) {
        // The Maxwell element (engine/series_link.h): the stretch through P (eq. 4.19),
        // the damper stepped implicitly, F = K (x - e); D is the damper's, not eq. 4.10's.
        const S x = m.p[l] == S(1) ? e
                    : e == S(0)    ? S(0)
                                   : std::copysign(std::pow(std::abs(e), m.p[l]), e);
        const S eNow = SeriesDamperStep(*damper, x, m.k[l], m.d[l], invH);
        if (updatePrevLength) *damper = eNow;
        spring = m.k[l] * (x - eNow);
        dL = 0;
      } else if (kind == LinkKind::kTable) {
        spring = static_cast<S>((*table)(static_cast<double>(e)));
      } else if (m.p[l] == S(1)) {
        spring = m.k[l] * e;
      } else if (e == S(0)) {
        spring = 0;  // sgn(0) = 0, also for P < 0
      } else {
        // eq. 4.19: sgn(L - L0) K |L - L0|^P
        // (K may be negative, as in the Cooper & Maddock pair of eq. 4.20.)
        spring = m.k[l] * std::copysign(std::pow(std::abs(e), m.p[l]), e);
      }
      const S F = (spring + m.d[l] * dL) / L;
      for (int c = 0; c < dims; ++c) fd[c] = F * d[c];
      on = true;
    }
    if (updatePrevLength) m.prevL[l] = L;
    return on;
  }

  // Every other link: kinds, power P, limits, ground damping, tables.
  template <int kDim, bool kVelocity, typename S>
  static void GeneralLinks(const TickRows<S>& m, int first, int last, const S* pos, const S* prev,
                           const S* vel, S* force, S invH, bool updatePrevLength) {
    const int dims = kDim > 0 ? kDim : m.dims;
    S fd[kDim > 0 ? kDim : kMaxDims];
    // The side table (vectors, force tables) in link order: a cursor follows l.
    size_t side = static_cast<size_t>(
        std::lower_bound(m.sideLink, m.sideLink + m.sideCount, first) - m.sideLink);
    for (int l = first; l < last; ++l) {
      const size_t r1 = static_cast<size_t>(m.m1[l]) * dims;
      const size_t r2 = static_cast<size_t>(m.m2[l]) * dims;
      const LinkKind kind = m.kind[l];
      const bool on =
          GeneralTerm<kDim, kVelocity>(m, l, side, pos, vel, invH, updatePrevLength, fd);
      if (kind != LinkKind::kPlain) ++side;
      if (IsSignedKind(kind)) {
        force[r1] -= fd[0];
        force[r2] += fd[0];
        continue;
      }
      S* fa = force + r1;
      S* fb = force + r2;
      if (on)
        for (int c = 0; c < dims; ++c) {
          fa[c] -= fd[c];
          fb[c] += fd[c];  // eq. 4.12
        }
      const S d2 = m.d2[l];
      if (d2 != S(0)) {  // ground damping: -D2 v on each of the two masses
        const S* a = pos + r1;
        const S* b = pos + r2;
        for (int c = 0; c < dims; ++c) {
          const S v1 = kVelocity ? vel[r1 + c] : (a[c] - prev[r1 + c]) * invH;
          const S v2 = kVelocity ? vel[r2 + c] : (b[c] - prev[r2 + c]) * invH;
          fa[c] -= d2 * v1;
          fb[c] -= d2 * v2;
        }
      }
    }
  }

  // The plan's segments in link order, each with its kernel.
  template <int kDim, bool kVelocity, typename S>
  static void Links(const TickRows<S>& m, const S* pos, const S* prev, const S* vel, S invH,
                    bool updatePrevLength) {
    S* force = m.force;
    if (!m.specialised) {  // debug switch: everything through the general kernel
      GeneralLinks<kDim, kVelocity>(m, 0, m.links, pos, prev, vel, force, invH, updatePrevLength);
      return;
    }
    using Kind = SegmentKind;
    const size_t segments = m.segments;
    for (size_t s = 0; s < segments; ++s) {
      const auto seg = m.Segment(s);
      const bool fresh = s < static_cast<size_t>(m.freshRuns);
      switch (seg.kind) {
        case Kind::kRun:
          if (updatePrevLength)
            RunLinks<kDim, kVelocity, true>(m, seg, pos, vel, force, invH, fresh);
          else
            RunLinks<kDim, kVelocity, false>(m, seg, pos, vel, force, invH, fresh);
          break;
        case Kind::kGather:
          LinearLinks<kDim, kVelocity>(m, seg.first, seg.first + seg.count, pos, vel, force, invH,
                                       updatePrevLength);
          break;
        case Kind::kGeneral:
          GeneralLinks<kDim, kVelocity>(m, seg.first, seg.first + seg.count, pos, prev, vel, force,
                                        invH, updatePrevLength);
          break;
      }
    }
  }

  template <bool kVelocity, typename S>
  static void DispatchLinks(const TickRows<S>& m, const S* pos, const S* prev, const S* vel, S invH,
                            bool updatePrevLength) {
    WithWidth(m.dims, [&](auto width) {
      Links<decltype(width)::value, kVelocity>(m, pos, prev, vel, invH, updatePrevLength);
    });
  }

  // eq. 4.5-4.7 with Te = h: x[n+1] = h^2 F/M + 2 x[n] - x[n-1], then the walls. The general
  // path: one mass at a time.
  template <int kDim, typename S>
  static void MsdMasses(const TickRows<S>& m, S h2, const S* prev, S* next) {
    const int dims = kDim > 0 ? kDim : m.dims;
    const S* pos = m.pos;
    const S* force = m.force;
    const S* lo = m.wallMin;
    const S* hi = m.wallMax;
    const int n = m.masses;
    for (int i = 0; i < n; ++i) {
      const size_t r = static_cast<size_t>(i) * dims;
      if (!m.mobile[i]) {
        for (int c = 0; c < dims; ++c) next[r + c] = pos[r + c];
        continue;
      }
      const S w = m.invMass[i] * h2;
      for (int c = 0; c < dims; ++c) {
        const S x = force[r + c] * w + S(2) * pos[r + c] - prev[r + c];
        next[r + c] = std::min(std::max(x, lo[c]), hi[c]);
      }
    }
  }

  // The same over the plan's mobile runs, branch free, with the guard's test folded in:
  // returns true when some position is not finite or beyond the guard's limit. In place
  // (next == prev) it reads and writes through one pointer, so the compiler vectorises it.
  // kUniformWalls: every axis has the same walls (the default ±1e10), so the clamp takes two
  // constants instead of two spread-out rows (two loads fewer per component).
  template <int kDim, bool kInPlace, bool kUniformWalls, typename S>
  static bool MsdMassRunsImpl(const TickRows<S>& m, S h2, const S* __restrict prevIn,
                              S* __restrict out) {
    const int dims = kDim > 0 ? kDim : m.dims;
    const S* __restrict pos = m.pos;
    const S* __restrict force = m.force;
    const S* __restrict invMass = m.invMass;
    const S* prev = kInPlace ? out : prevIn;
    S lo[kDim > 0 ? kDim : kMaxDims], hi[kDim > 0 ? kDim : kMaxDims];
    for (int c = 0; c < dims; ++c) lo[c] = m.wallMin[c], hi[c] = m.wallMax[c];
    const S limit = m.guardLimit;
    // The flag (0 or 1 in S) is OR-ed as the bits of S: a count in S would be a sequential
    // floating-point reduction (two dependent adds per vector), and a bool turned into an
    // integer does not vectorise for double on SSE2. Bits of 1.0 are non-zero, of 0.0 zero.
    using Mask = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    auto flag = [limit](S x) { return std::bit_cast<Mask>(std::abs(x) <= limit ? S(0) : S(1)); };
    Mask bad = 0;
    const int* runs = m.mobileRuns;
    const size_t runCount = m.mobileRunValues;
    if constexpr (kDim == 1) {
      for (size_t r = 0; r < runCount; r += 2) {
        const int end = runs[r + 1];
        for (int i = runs[r]; i < end; ++i) {
          S x = force[i] * (invMass[i] * h2) + S(2) * pos[i] - prev[i];
          x = std::min(std::max(x, lo[0]), hi[0]);
          out[i] = x;
          bad |= flag(x);
        }
      }
    } else {
      // Rows of several axes: tiles of masses flattened to components, with the per-mass
      // weight and the per-axis walls spread out, so the loop is stride 1 for any width.
      constexpr int kTile = kDim > 0 && kDim <= 4 ? 128 : 16;
      constexpr int kWidth = kDim > 0 ? kDim : kMaxDims;
      S wallLo[kTile * kWidth], wallHi[kTile * kWidth], weight[kTile * kWidth];
      for (int j = 0; j < kTile; ++j)
        for (int c = 0; c < dims; ++c) wallLo[j * dims + c] = lo[c], wallHi[j * dims + c] = hi[c];
      for (size_t r = 0; r < runCount; r += 2) {
        const int end = runs[r + 1];
        for (int t0 = runs[r]; t0 < end; t0 += kTile) {
          const int n = std::min(kTile, end - t0);
          for (int j = 0; j < n; ++j) {
            const S w = invMass[t0 + j] * h2;
            for (int c = 0; c < dims; ++c) weight[j * dims + c] = w;
          }
          const size_t row = static_cast<size_t>(t0) * dims;
          const int comps = n * dims;
          for (int c = 0; c < comps; ++c) {
            S x = force[row + c] * weight[c] + S(2) * pos[row + c] - prev[row + c];
            if constexpr (kUniformWalls)
              x = std::min(std::max(x, lo[0]), hi[0]);
            else
              x = std::min(std::max(x, wallLo[c]), wallHi[c]);
            out[row + c] = x;
            bad |= flag(x);
          }
        }
      }
    }
    for (size_t f = 0; f < m.fixedCount; ++f) {  // a fixed mass never moves
      const int i = m.fixedMasses[f];
      const size_t row = static_cast<size_t>(i) * dims;
      for (int c = 0; c < dims; ++c) {
        out[row + c] = pos[row + c];
        bad |= flag(pos[row + c]);
      }
    }
    return bad != 0;
  }

  template <int kDim, typename S>
  static bool MsdMassRuns(const TickRows<S>& m, S h2, const S* prev, S* next) {
    bool uniform = kDim != 1;  // 1-D has one wall pair anyway
    for (int c = 1; c < m.dims; ++c)
      uniform &= m.wallMin[c] == m.wallMin[0] && m.wallMax[c] == m.wallMax[0];
    if (prev == next) {
      if (uniform)
        return MsdMassRunsImpl<kDim, true, true>(m, h2, static_cast<const S*>(nullptr), next);
      return MsdMassRunsImpl<kDim, true, false>(m, h2, static_cast<const S*>(nullptr), next);
    }
    if (uniform) return MsdMassRunsImpl<kDim, false, true>(m, h2, prev, next);
    return MsdMassRunsImpl<kDim, false, false>(m, h2, prev, next);
  }

  // Returns true when the guard must look (always on the general path).
  template <typename S>
  static bool DispatchMsdMasses(const TickRows<S>& m, S h2, const S* prev, S* next) {
    if (!m.specialised) {
      WithWidth(m.dims, [&](auto width) { MsdMasses<decltype(width)::value>(m, h2, prev, next); });
      return true;
    }
    return WithWidth(
        m.dims, [&](auto width) { return MsdMassRuns<decltype(width)::value>(m, h2, prev, next); });
  }

  // A 1-D chain in the report's scheme: the plan is one run of offset 1 through every mass
  // (link j joins masses j and j + 1; Model::IsChain). Links, forces and the mass stage in one
  // call, in place (x[n+1] over x[n-1]), with the operations of RunLinks<1>, its fresh chain
  // accumulation and MsdMassRunsImpl<1> in the same order, so the same bits; what it saves is
  // their separate passes and per-tick setup (at one tick a sample, most of a short chain's
  // cost). fresh: the force rows start from 0, else from the messages' forces already in them.
  // Returns true when the guard must look, as MsdMassRuns.
  template <typename S>
  static bool ChainMsd(const TickRows<S>& m, S h2, S invH, bool fresh) {
    if (fresh) return ChainMsdImpl<true>(m, h2, invH);
    return ChainMsdImpl<false>(m, h2, invH);
  }

  template <bool kFresh, typename S>
  static bool ChainMsdImpl(const TickRows<S>& m, S h2, S invH) {
    // The guard's flag as in MsdMassRunsImpl: OR-ed as the bits of S.
    using Mask = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    constexpr int kTile = 256;
    const int links = m.links;  // = masses - 1
    const S* __restrict pos = m.pos;
    S* __restrict out = m.prev;  // x[n-1] in, x[n+1] out
    S* __restrict force = m.force;
    const S* __restrict invMass = m.invMass;
    const S lo = m.wallMin[0], hi = m.wallMax[0];
    const S limit = m.guardLimit;
    const int* runs = m.mobileRuns;
    const size_t runValues = m.mobileRunValues;
    size_t r = 0;  // the mobile run the next tile starts in
    Mask bad = 0;
    S fd[kTile];
    for (int t0 = 0; t0 < links; t0 += kTile) {
      const int n = std::min(kTile, links - t0);
      const S* __restrict x = pos + t0;
      const S* __restrict k = m.k + t0;
      const S* __restrict dmp = m.d + t0;
      const S* __restrict l0 = m.l0 + t0;
      S* __restrict prevL = m.prevL + t0;
      for (int j = 0; j < n; ++j) {
        const S d = x[j] - x[j + 1];
        const S L = std::abs(d);  // eq. 4.13-4.14 in 1-D
        const S on = static_cast<S>(L > S(0));
        const S dL = (L - prevL[j]) * invH;                                       // eq. 4.10
        const S F = on * (k[j] * (L - l0[j]) + dmp[j] * dL) / (L + (S(1) - on));  // eq. 4.11
        fd[j] = F * d;
        prevL[j] = L;
      }
      // eq. 4.12: mass t0 + j gets +F·d of link j - 1, then -F·d of link j. Mass t0 holds
      // the last tile's +F·d already (or, in the first tile, its start).
      S* __restrict f = force + t0;
      f[0] = ((t0 == 0 && kFresh) ? S(0) : f[0]) - fd[0];
      for (int j = 1; j < n; ++j) f[j] = ((kFresh ? S(0) : f[j]) + fd[j - 1]) - fd[j];
      f[n] = (kFresh ? S(0) : f[n]) + fd[n - 1];
      // eq. 4.5-4.7 for the mobile masses whose force is now complete: [t0, t0 + n), and the
      // last mass with the last tile.
      const int done = t0 + n == links ? links + 1 : t0 + n;
      for (; r < runValues; r += 2) {
        const int b = std::max(runs[r], t0), e = std::min(runs[r + 1], done);
        for (int i = b; i < e; ++i) {
          S next = force[i] * (invMass[i] * h2) + S(2) * pos[i] - out[i];
          next = std::min(std::max(next, lo), hi);
          out[i] = next;
          bad |= std::bit_cast<Mask>(std::abs(next) <= limit ? S(0) : S(1));
        }
        if (runs[r + 1] > done) break;  // the run goes on in the next tile
      }
    }
    for (size_t i = 0; i < m.fixedCount; ++i) {  // a fixed mass never moves
      const int at = m.fixedMasses[i];
      out[at] = pos[at];
      bad |= std::bit_cast<Mask>(std::abs(pos[at]) <= limit ? S(0) : S(1));
    }
    return bad != 0;
  }

  // The velocity schemes' mass stages, one mass at a time at the scene's width (its weight
  // 1/M in a register); the expressions are the schemes' as step.cpp wrote them per element.
  template <int kDim, VelocityStage kStage, typename S>
  static void VelocityMassesImpl(const TickRows<S>& m, int rk4Stage, S h) {
    const int dims = kDim > 0 ? kDim : m.dims;
    const int n = m.masses;
    S* __restrict pos = m.pos;
    S* __restrict prev = m.prev;
    S* __restrict vel = m.vel;
    S* __restrict acc = m.acc;
    const S* __restrict force = m.force;
    const S* __restrict invMass = m.invMass;
    S* __restrict x0 = m.x0;
    S* __restrict v0 = m.v0;
    S* __restrict kx = m.kx;
    S* __restrict kv = m.kv;
    static constexpr S kWeight[4] = {1, 2, 2, 1};
    static constexpr S kAdvance[3] = {0.5, 0.5, 1};
    for (int i = 0; i < n; ++i) {
      const S w = invMass[i];  // 0 for a fixed mass: it never accelerates
      const size_t row = static_cast<size_t>(i) * dims;
      for (int c = 0; c < dims; ++c) {
        const size_t r = row + c;
        if constexpr (kStage == VelocityStage::kSymplecticEuler) {
          vel[r] += h * force[r] * w;
          prev[r] = pos[r];
          pos[r] += h * vel[r];
        } else if constexpr (kStage == VelocityStage::kVerletPredict) {
          acc[r] = force[r] * w;
          prev[r] = pos[r];
          pos[r] += h * vel[r] + S(0.5) * h * h * acc[r];
          vel[r] += h * acc[r];  // predicted speed for the damping of the second evaluation
        } else if constexpr (kStage == VelocityStage::kVerletCorrect) {
          // v[n+1] = v[n] + h (a + a') / 2, with v[n] = predicted - h a
          vel[r] += S(0.5) * h * (force[r] * w - acc[r]);
        } else {
          const S a = force[r] * w;
          kx[r] += kWeight[rk4Stage] * vel[r];
          kv[r] += kWeight[rk4Stage] * a;
          if (rk4Stage < 3) {
            const S step = kAdvance[rk4Stage] * h;
            const S v = vel[r];
            pos[r] = x0[r] + step * v;
            vel[r] = v0[r] + step * a;
          }
        }
      }
    }
  }

  template <int kDim, typename S>
  static void VelocityMassesOf(const TickRows<S>& m, VelocityStage stage, int rk4Stage, S h) {
    switch (stage) {
      case VelocityStage::kSymplecticEuler:
        return VelocityMassesImpl<kDim, VelocityStage::kSymplecticEuler>(m, rk4Stage, h);
      case VelocityStage::kVerletPredict:
        return VelocityMassesImpl<kDim, VelocityStage::kVerletPredict>(m, rk4Stage, h);
      case VelocityStage::kVerletCorrect:
        return VelocityMassesImpl<kDim, VelocityStage::kVerletCorrect>(m, rk4Stage, h);
      case VelocityStage::kRk4:
        return VelocityMassesImpl<kDim, VelocityStage::kRk4>(m, rk4Stage, h);
    }
  }

  template <typename S>
  static void VelocityMasses(const TickRows<S>& m, VelocityStage stage, int rk4Stage, S h) {
    WithWidth(m.dims,
              [&](auto width) { VelocityMassesOf<decltype(width)::value>(m, stage, rk4Stage, h); });
  }

  // The entry points of a tick that the table below exposes.
  template <typename S>
  static void EvalLinks(const TickRows<S>& m, const S* pos, const S* prev, const S* vel, S invH,
                        bool updatePrevLength) {
    if (vel)
      DispatchLinks<true>(m, pos, prev, vel, invH, updatePrevLength);
    else
      DispatchLinks<false>(m, pos, prev, vel, invH, updatePrevLength);
  }

  template <typename S>
  static constexpr KernelTable<S> kTable{&EvalLinks<S>,
                                         &DispatchMsdMasses<S>,
                                         &VelocityMasses<S>,
                                         &ChainMsd<S>,
                                         &GatherKernels<Isa>::template LinkPass<S>,
                                         &GatherKernels<Isa>::template ForcePass<S>,
                                         &GatherKernels<Isa>::template MsdPass<S>};
};

}  // namespace msd

#include "engine/gather_kernels.h"
