// d·d in the one order every kernel and Model::Length use, so the general and specialised
// paths, and a link's length at creation, agree to the bit.
#pragma once

namespace msd {

// Up to 3 axes in axis order (1-D to 3-D keep their bits, the Faust check among them).
// Wider rows (4 axes and more, the 13-D scale) in 4 partial sums over the axes c = 0, 1, 2,
// 3 mod 4, then (s0 + s1) + (s2 + s3): a fixed order, so results are deterministic, and one
// the compiler turns into vector operations.
template <typename S>
inline S SumSquares(const S* d, int dims) {
  if (dims <= 3) {
    S sq = 0;
    for (int c = 0; c < dims; ++c) sq += d[c] * d[c];
    return sq;
  }
  S s[4] = {0, 0, 0, 0};
  const int body = dims & ~3;
  for (int c = 0; c < body; c += 4)
    for (int k = 0; k < 4; ++k) s[k] += d[c + k] * d[c + k];
  for (int c = body; c < dims; ++c) s[c - body] += d[c] * d[c];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

}  // namespace msd
