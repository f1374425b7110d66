// Offline renders are deterministic and do not depend on the callback's block size
// (the same output for any block size): ticks fall on fixed samples and events on their
// sample offset, so the split of a render into blocks must not change a single sample.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr double kSeconds = 8.0;  // the whole demo: every gesture and note is inside

std::vector<float> RenderDemo(const std::string& preset, int blockFrames) {
  const SceneDef def = LoadPresetDef(preset);
  RenderSpec spec;
  spec.seconds = kSeconds;
  spec.blockFrames = blockFrames;
  spec.midi = DemoMidi(def);
  return RenderMono(def, spec);
}

// The first sample where two renders differ, or -1.
long long FirstDifference(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return static_cast<long long>(i);
  return -1;
}

class Invariance : public ::testing::TestWithParam<const char*> {};

TEST_P(Invariance, RenderingTwiceGivesTheSameSamples) {
  const std::vector<float> a = RenderDemo(GetParam(), 256);
  const std::vector<float> b = RenderDemo(GetParam(), 256);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kSeconds * kRate));
  float peak = 0.0f;
  for (float v : a) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 0.01f) << "a silent render proves nothing";
  EXPECT_EQ(FirstDifference(a, b), -1);
}

TEST_P(Invariance, BlockSizeDoesNotChangeASample) {
  const std::vector<float> reference = RenderDemo(GetParam(), 256);
  for (int block : {1, 7, 64, 512}) {
    const long long at = FirstDifference(reference, RenderDemo(GetParam(), block));
    EXPECT_EQ(at, -1) << "block " << block << " differs from block 256 at sample " << at << " ("
                      << static_cast<double>(at) / kRate << " s)";
  }
}

INSTANTIATE_TEST_SUITE_P(Instruments, Invariance,
                         ::testing::Values("additive", "granular", "scale13", "sine"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace msd::test
