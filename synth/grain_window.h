#pragma once

#include <vector>

namespace msd::synth {

// Grain envelopes (report §5.1.3). Each is tabulated once at construction and read with
// linear interpolation, so a grain pays two loads per sample whatever the shape.
enum class GrainWindow {
  kHann,      // 0.5 - 0.5 cos(2 pi t)
  kTukey,     // flat top, cosine tapers over the first and last quarter (alpha = 0.5)
  kTriangle,  // 1 - |2t - 1|
};

class GrainWindowTables {
 public:
  static constexpr int kSize = 2048;  // intervals; each table has kSize + 1 points

  GrainWindowTables();
  // Table for `window`; index t * kSize for t in [0, 1].
  const float* Table(GrainWindow window) const;

 private:
  std::vector<float> hann_;
  std::vector<float> tukey_;
  std::vector<float> triangle_;
};

}  // namespace msd::synth
