// The link pass of the slot form for 3-D double rows, in AVX-512 (VL) registers: each mass's
// row (x, y, z) is one masked 256-bit load, so a link's d = x1 - x2 (eq. 4.13) is one
// subtraction; four links' rows are transposed to axis rows for the length, eq. 4.10-4.11
// and the projection (4.15-4.17), and each F·d row goes to its slots with one masked store.
// The same IEEE operations in the same order as GatherKernels::LinkTile (d·d in axis order,
// no FMA), so the same bits. Whether each force applies (TickRows::linkOn) stays in the tile:
// the slot form reads it nowhere else. Included by gather_kernels.h, inside step_avx512.cpp's
// `#pragma GCC target`; GCC on x86-64 only, as that file.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace msd {

struct GatherRows3 {
  static constexpr int kTile = 64;

  // Links [first, first + n), n <= kTile and a multiple of 4, of the slot form; applyMasks is
  // GatherKernels::kApplyMasks. Three passes over the tile, so that the lengths and forces of many
  // links are in flight at once: the rows and their transposes, then eq. 4.10-4.11 across
  // the tile (stride 1: the compiler vectorises it), then the F·d rows into the slots.
  template <bool kUpdatePrev>
  static void Links(const TickRows<double>& m, int first, int n, const double* pos, double invH,
                    unsigned applyMasks) {
    const __mmask8 xyz = 0x7;
    alignas(64) double row[kTile][4], x[kTile], y[kTile], z[kTile], F[kTile];
    const int* m1 = m.m1 + first;
    const int* m2 = m.m2 + first;
    for (int j = 0; j < n; j += 4) {
      __m256d d[4];
      for (int q = 0; q < 4; ++q) {
        d[q] = _mm256_sub_pd(_mm256_maskz_loadu_pd(xyz, pos + 3 * static_cast<size_t>(m1[j + q])),
                             _mm256_maskz_loadu_pd(xyz, pos + 3 * static_cast<size_t>(m2[j + q])));
        _mm256_store_pd(row[j + q], d[q]);
      }
      const __m256d xz01 = _mm256_unpacklo_pd(d[0], d[1]), y01 = _mm256_unpackhi_pd(d[0], d[1]);
      const __m256d xz23 = _mm256_unpacklo_pd(d[2], d[3]), y23 = _mm256_unpackhi_pd(d[2], d[3]);
      _mm256_store_pd(x + j, _mm256_permute2f128_pd(xz01, xz23, 0x20));
      _mm256_store_pd(y + j, _mm256_permute2f128_pd(y01, y23, 0x20));
      _mm256_store_pd(z + j, _mm256_permute2f128_pd(xz01, xz23, 0x31));
    }
    const double* __restrict k = m.k + first;
    const double* __restrict dmp = m.d + first;
    const double* __restrict l0 = m.l0 + first;
    double* __restrict prevL = m.prevL + first;
    alignas(64) std::int32_t on[kTile];  // TickRows::linkOn's values, read by the stores only
    for (int j = 0; j < n; ++j) {        // as GatherKernels::LinkTile, the same operations
      // d·d in axis order: (0 + x²) is x² exactly, so ((x² + y²) + z²).
      const double sq = (x[j] * x[j] + y[j] * y[j]) + z[j] * z[j];
      const double L = std::sqrt(sq);  // eq. 4.13-4.14
      const double pos1 = static_cast<double>(L > 0.0);
      const double dL = (L - prevL[j]) * invH;                                // eq. 4.10
      F[j] = pos1 * (k[j] * (L - l0[j]) + dmp[j] * dL) / (L + (1.0 - pos1));  // eq. 4.11
      on[j] = static_cast<std::int32_t>(
          pos1 * (2.0 - static_cast<double>(L < std::numeric_limits<double>::infinity())));
      if constexpr (kUpdatePrev) prevL[j] = L;
    }
    // Whether each force applies: GatherKernels::Applies, across the tile.
    const std::uint8_t* __restrict cls = m.linkClass + first;
    alignas(64) std::int32_t apply[kTile];
    for (int j = 0; j < n; ++j)
      apply[j] = static_cast<std::int32_t>(applyMasks >> (3 * cls[j] + on[j]) & 1u);
    const std::uint32_t* slotOf = m.slotOf + 2 * static_cast<size_t>(first);
    const __m256d minusZero = _mm256_set1_pd(-0.0);
    for (int j = 0; j < n; ++j) {
      double* s1 = m.slotRows + slotOf[2 * j];
      double* s2 = m.slotRows + slotOf[2 * j + 1];
      if (apply[j]) {
        const __m256d t = _mm256_mul_pd(_mm256_set1_pd(F[j]), _mm256_load_pd(row[j]));
        _mm256_mask_storeu_pd(s1, xyz, _mm256_xor_pd(t, minusZero));  // -F·d on mass 1
        _mm256_mask_storeu_pd(s2, xyz, t);                            // +F·d on mass 2
      } else {
        _mm256_mask_storeu_pd(s1, xyz, minusZero);
        _mm256_mask_storeu_pd(s2, xyz, minusZero);
      }
    }
  }
};

}  // namespace msd
#endif
