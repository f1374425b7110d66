// Granular (report §5.1.3): grains read the right region at the right pitch, heads, pool,
// determinism and block invariance.
#include "synth/granular.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "block_runner.h"

namespace msd::synth {
namespace {

constexpr float kGrainRate = 48000.0f;

// Ramp source: frame i holds i / (frames - 1), so a sample's value says where it was read.
std::vector<float> Ramp(std::size_t frames) {
  std::vector<float> s(frames);
  for (std::size_t i = 0; i < frames; ++i)
    s[i] = static_cast<float>(i) / static_cast<float>(frames - 1);
  return s;
}

double Hann(double t) {
  return 0.5 - 0.5 * std::cos(2.0 * M_PI * t);
}

struct GrainRun {
  std::size_t begin;
  std::size_t length;
};

// Non-overlapping grains are the runs of non-zero output.
std::vector<GrainRun> FindGrains(const std::vector<float>& x) {
  std::vector<GrainRun> runs;
  std::size_t i = 0;
  while (i < x.size()) {
    if (x[i] == 0.0f) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < x.size() && x[j] != 0.0f) ++j;
    runs.push_back({i, j - i});
    i = j;
  }
  return runs;
}

TEST(Granular, GrainsReadTheHeadRegionAtThePitch) {
  constexpr std::size_t kFrames = 48000;
  const std::vector<float> source = Ramp(kFrames);
  for (float pitch : {1.0f, 2.0f, 0.5f}) {
    for (float position : {0.1f, 0.5f, 0.8f}) {
      Granular granular({.maxGrains = 4, .numHeads = 1, .seed = 3});
      granular.Init(kGrainRate);
      granular.SetSource(source.data(), kFrames, 1);
      granular.SetGrainLength(0.01f);  // 480 samples
      granular.SetDensity(20.0f);      // one grain every 2400 samples: no overlap
      granular.SetPitch(pitch);
      granular.SetHeadPosition(0, position);
      granular.SetHeadGain(0, 1.0f);
      std::vector<float> out(24000);
      granular.ProcessBlock(out);
      const std::vector<GrainRun> grains = FindGrains(out);
      ASSERT_GE(grains.size(), 8u);
      for (const GrainRun& g : grains) {
        if (g.begin == 0 || g.begin + 480 > out.size()) continue;  // cut by the buffer
        // Hann starts at exactly 0, so the grain's first non-zero sample is age 1.
        for (std::size_t age = 48; age < 432; ++age) {
          const double w = Hann(static_cast<double>(age) / 480.0);
          const double read = out[g.begin - 1 + age] / w;
          const double expected = (position * (kFrames - 1) + age * pitch) / (kFrames - 1);
          ASSERT_NEAR(read, expected, 2e-4) << "pitch " << pitch << " position " << position;
        }
      }
    }
  }
}

TEST(Granular, GrainNearTheEndIsMovedToFit) {
  constexpr std::size_t kFrames = 4800;
  const std::vector<float> source = Ramp(kFrames);
  Granular granular({.maxGrains = 4, .numHeads = 1, .seed = 3});
  granular.Init(kGrainRate);
  granular.SetSource(source.data(), kFrames, 1);
  granular.SetGrainLength(0.02f);  // 960 samples
  granular.SetDensity(10.0f);
  granular.SetHeadPosition(0, 1.0f);
  std::vector<float> out(9600);
  granular.ProcessBlock(out);
  const std::vector<GrainRun> grains = FindGrains(out);
  ASSERT_FALSE(grains.empty());
  // Its middle (age 480, window 1) reads about 480 frames before the end, not past it.
  const GrainRun& g = grains.back();
  const double mid = out[g.begin - 1 + 480];
  EXPECT_NEAR(mid, (kFrames - 1 - 480.0) / (kFrames - 1), 1e-3);
}

TEST(Granular, HeadGainScalesItsGrains) {
  constexpr std::size_t kFrames = 48000;
  const std::vector<float> source(kFrames, 0.5f);
  auto peak = [&](float gain) {
    Granular granular({.maxGrains = 8, .numHeads = 1, .seed = 3});
    granular.Init(kGrainRate);
    granular.SetSource(source.data(), kFrames, 1);
    granular.SetGrainLength(0.01f);
    granular.SetDensity(20.0f);
    granular.SetHeadGain(0, gain);
    std::vector<float> out(9600);
    granular.ProcessBlock(out);
    float p = 0.0f;
    for (float s : out) p = std::max(p, s);
    return p;
  };
  EXPECT_NEAR(peak(1.0f), 0.5f, 1e-3f);
  EXPECT_NEAR(peak(0.25f), 0.125f, 1e-3f);
  EXPECT_EQ(peak(0.0f), 0.0f);
}

TEST(Granular, StereoSourceKeepsChannelsAndMonoSourceIsCentred) {
  constexpr std::size_t kFrames = 9600;
  std::vector<float> stereo(2 * kFrames);
  for (std::size_t i = 0; i < kFrames; ++i) {
    stereo[2 * i] = 0.25f;
    stereo[2 * i + 1] = -0.75f;
  }
  Granular granular({.maxGrains = 16, .numHeads = 2, .seed = 5});
  granular.Init(kGrainRate);
  granular.SetSource(stereo.data(), kFrames, 2);
  granular.SetGrainLength(0.05f);
  granular.SetDensity(30.0f);
  std::vector<float> l(9600), r(9600), m(9600);
  granular.ProcessBlock(l, r);
  float energy = 0.0f;
  for (std::size_t i = 0; i < l.size(); ++i) {
    ASSERT_NEAR(r[i], -3.0f * l[i], 1e-5f);  // each channel read from its own channel
    energy += l[i] * l[i];
  }
  EXPECT_GT(energy, 1.0f);
  granular.ProcessBlock(m);  // mono out: (L + R) / 2 = -0.25 * window
  float minimum = 0.0f;
  for (float s : m) minimum = std::min(minimum, s);
  EXPECT_LT(minimum, -0.2f);
  EXPECT_GE(minimum, -0.5f - 1e-5f);  // at most two overlapping grains
}

TEST(Granular, FullPoolDropsGrainsAndStaysBounded) {
  const std::vector<float> source(48000, 1.0f);
  Granular granular({.maxGrains = 16, .numHeads = 8, .seed = 9});
  granular.Init(kGrainRate);
  granular.SetSource(source.data(), source.size(), 1);
  granular.SetGrainLength(0.5f);
  granular.SetDensity(100.0f);
  for (int h = 0; h < 8; ++h) granular.SetHeadGain(h, 1.0f);
  std::vector<float> out(512);
  for (int i = 0; i < 100; ++i) {
    granular.ProcessBlock(out);
    ASSERT_LE(granular.ActiveGrains(), 16u);
    for (float s : out) ASSERT_LE(std::fabs(s), 16.0f + 1e-3f);
  }
  EXPECT_EQ(granular.ActiveGrains(), 16u);
  EXPECT_GT(granular.DroppedGrains(), 0u);
}

std::vector<float> RenderScenario(std::size_t block, uint32_t seed) {
  constexpr std::size_t kFrames = 30000;
  constexpr std::size_t kTotal = 12000;
  static const std::vector<float> source = [] {
    std::vector<float> s(2 * kFrames);
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::sin(0.0037f * static_cast<float>(i));
    return s;
  }();
  Granular granular({.maxGrains = 64, .numHeads = 8, .seed = seed});
  granular.Init(kGrainRate);
  granular.SetSource(source.data(), kFrames, 2);
  granular.SetGrainLength(0.013f);
  granular.SetPitch(1.3f);
  granular.SetPositionJitter(0.2f);
  granular.SetTimingJitter(0.5f);
  std::vector<float> left(kTotal), right(kTotal);
  const std::vector<std::size_t> events = {0, 999, 1000, 3333, 5000, 8191};
  int round = 0;
  test::RunInBlocks(
      kTotal, block, events,
      [&](std::size_t) {
        ++round;
        granular.SetDensity(200.0f + 150.0f * static_cast<float>(round % 3));
        granular.SetWindow(round % 2 ? GrainWindow::kHann : GrainWindow::kTukey);
        for (int h = 0; h < 8; ++h) {
          granular.SetHeadPosition(h, static_cast<float>((h * 3 + round) % 8) / 8.0f);
          granular.SetHeadGain(h, 0.1f * static_cast<float>((h + round) % 4));
        }
      },
      [&](std::size_t at, std::size_t n) {
        granular.ProcessBlock(std::span(left).subspan(at, n), std::span(right).subspan(at, n));
      });
  left.insert(left.end(), right.begin(), right.end());
  return left;
}

TEST(Granular, BlockSizeInvariantBitExact) {
  const std::vector<float> reference = RenderScenario(1, 11);
  float energy = 0.0f;
  for (float s : reference) energy += s * s;
  ASSERT_GT(energy, 1.0f);
  for (std::size_t block : {7u, 64u, 512u}) {
    const std::vector<float> x = RenderScenario(block, 11);
    for (std::size_t i = 0; i < x.size(); ++i)
      ASSERT_EQ(x[i], reference[i]) << block << " at " << i;
  }
}

TEST(Granular, SeedDecidesTheJitter) {
  EXPECT_EQ(RenderScenario(64, 11), RenderScenario(64, 11));
  EXPECT_NE(RenderScenario(64, 11), RenderScenario(64, 12));
}

TEST(Granular, NoSourceIsSilent) {
  Granular granular;
  granular.Init(kGrainRate);
  granular.SetSource(nullptr, 100, 1);
  std::vector<float> out(4800, 1.0f);
  granular.ProcessBlock(out);
  for (float s : out) ASSERT_EQ(s, 0.0f);
  EXPECT_EQ(granular.ActiveGrains(), 0u);
}

}  // namespace
}  // namespace msd::synth
