// OscillatorBank (report §5.1.2): pitch, glides, phase continuity, pan, block invariance.
#include "synth/oscillator_bank.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "block_runner.h"
#include "spectrum.h"
#include "synth/fast_sine.h"

namespace msd::synth {
namespace {

std::vector<float> Render(OscillatorBank& bank, std::size_t n) {
  std::vector<float> out(n);
  bank.ProcessBlock(out);
  return out;
}

float MaxStep(const std::vector<float>& x, std::size_t from = 1) {
  float worst = 0.0f;
  for (std::size_t i = std::max<std::size_t>(from, 1); i < x.size(); ++i) {
    worst = std::max(worst, std::fabs(x[i] - x[i - 1]));
  }
  return worst;
}

TEST(OscillatorBank, PartialPeaksInItsFftBin) {
  constexpr std::size_t kN = 8192;
  for (float rate : {22050.0f, 48000.0f, 192000.0f}) {
    for (float hz : {100.0f, 440.0f, 1234.5f, 9876.0f}) {
      OscillatorBank bank(1024);
      bank.Init(rate);
      bank.SetFrequency(700, hz);  // a partial far from the first chunk
      bank.SetAmplitude(700, 0.5f);
      bank.JumpToTargets();
      const std::vector<float> x = Render(bank, kN);
      EXPECT_EQ(test::PeakBin(x), test::ExpectedBin(hz, rate, kN)) << hz << " Hz at " << rate;
    }
  }
}

TEST(OscillatorBank, TwoPartialsKeepTheirAmplitudeRatio) {
  constexpr std::size_t kN = 16384;
  constexpr float kRate = 48000.0f;
  OscillatorBank bank(16);
  bank.Init(kRate);
  // Bin-centred frequencies, so the window's scalloping is the same for both.
  const float f1 = 300.0f * kRate / kN;
  const float f2 = 900.0f * kRate / kN;
  bank.SetFrequency(3, f1);
  bank.SetAmplitude(3, 0.6f);
  bank.SetFrequency(12, f2);
  bank.SetAmplitude(12, 0.2f);
  bank.JumpToTargets();
  const std::vector<double> mag = test::MagnitudeSpectrum(Render(bank, kN));
  EXPECT_NEAR(mag[300] / mag[900], 3.0, 0.01);
}

TEST(OscillatorBank, AmplitudeGlideHasNoStep) {
  // A sine of amplitude <= 1 moves at most 2 sin(pi f / sr) per sample; a linear glide over
  // G samples adds at most 1/G. A target applied without a glide would step by up to 1.
  constexpr float kRate = 48000.0f;
  constexpr float kHz = 1000.0f;
  constexpr float kGlide = 0.01f;
  OscillatorBank bank(8);
  bank.Init(kRate);
  bank.SetAmplitudeGlide(kGlide);
  bank.SetFrequency(0, kHz);
  bank.JumpToTargets();
  std::vector<float> out;
  // Targets change at many phases of the sine, up and down, some mid-glide.
  const float targets[] = {1.0f, 0.0f, 0.8f, -1.0f, 0.3f, 1.0f, 0.0f};
  const std::size_t holds[] = {700, 480, 1003, 250, 977, 2000, 1500};
  for (int i = 0; i < 7; ++i) {
    bank.SetAmplitude(0, targets[i]);
    const std::vector<float> part = Render(bank, holds[i]);
    out.insert(out.end(), part.begin(), part.end());
  }
  const float bound =
      2.0f * std::sin(static_cast<float>(M_PI) * kHz / kRate) + 2.0f / (kGlide * kRate) + 1e-5f;
  EXPECT_LE(MaxStep(out), bound);
  // The glide reaches its target: the last 1000 samples have amplitude 0 (target 0 at the end).
  float tail = 0.0f;
  for (std::size_t i = out.size() - 1000; i < out.size(); ++i)
    tail = std::max(tail, std::fabs(out[i]));
  EXPECT_EQ(tail, 0.0f);
  // And it takes the glide time: 240 samples (half of 10 ms) after 0 -> 1 the envelope is 0.5.
  OscillatorBank half(8);
  half.Init(kRate);
  half.SetAmplitudeGlide(kGlide);
  half.SetFrequency(0, 250.0f);  // period 192 samples
  half.JumpToTargets();
  half.SetAmplitude(0, 1.0f);
  const std::vector<float> ramp = Render(half, 480 + 192);
  float early = 0.0f;
  float late = 0.0f;
  for (std::size_t i = 144; i < 336; ++i) early = std::max(early, std::fabs(ramp[i]));
  for (std::size_t i = 480; i < ramp.size(); ++i) late = std::max(late, std::fabs(ramp[i]));
  EXPECT_NEAR(early, 0.5f, 0.21f);  // envelope over [0.3, 0.7] in that window
  EXPECT_NEAR(late, 1.0f, 1e-3f);
}

TEST(OscillatorBank, PhaseIsContinuousThroughFrequencyChanges) {
  constexpr float kRate = 48000.0f;
  OscillatorBank bank(8);
  bank.Init(kRate);
  bank.SetFrequencyGlide(0.0f);  // one-sample frequency change: only the phase keeps it smooth
  bank.SetFrequency(5, 440.0f);
  bank.SetAmplitude(5, 1.0f);
  bank.JumpToTargets();
  std::vector<float> out;
  const float freqs[] = {660.0f, 517.0f, 3000.0f, 440.0f};
  for (float hz : freqs) {
    const std::vector<float> part = Render(bank, 333);
    out.insert(out.end(), part.begin(), part.end());
    bank.SetFrequency(5, hz);
  }
  const float bound = 2.0f * std::sin(static_cast<float>(M_PI) * 3000.0f / kRate) + 1e-5f;
  EXPECT_LE(MaxStep(out), bound);
}

TEST(OscillatorBank, SilentPartialKeepsExactPhase) {
  // A partial silenced and brought back is skipped while silent; its phase must still be where
  // it would be had it played throughout: sample n is sin(2 pi (n + 1) inc / 2^32).
  constexpr float kRate = 44100.0f;
  constexpr float kHz = 523.25f;
  OscillatorBank bank(64);
  bank.Init(kRate);
  bank.SetAmplitudeGlide(0.002f);
  bank.SetFrequency(40, kHz);
  bank.SetAmplitude(40, 1.0f);
  bank.JumpToTargets();
  std::vector<float> out = Render(bank, 1000);
  bank.SetAmplitude(40, 0.0f);
  for (int i = 0; i < 37; ++i) {
    const std::vector<float> part = Render(bank, 331);
    out.insert(out.end(), part.begin(), part.end());
  }
  bank.SetAmplitude(40, 1.0f);
  const std::vector<float> part = Render(bank, 3000);
  out.insert(out.end(), part.begin(), part.end());
  const uint32_t inc = PhaseIncrement(kHz, kRate);
  for (std::size_t n = out.size() - 1000; n < out.size(); ++n) {
    const float expected = SineOfPhase(static_cast<uint32_t>((n + 1) * static_cast<uint64_t>(inc)));
    ASSERT_NEAR(out[n], expected, 1e-6f) << n;
  }
}

TEST(OscillatorBank, EqualPowerPan) {
  OscillatorBank bank(4, 2);
  bank.Init(48000.0f);
  bank.SetFrequency(0, 1000.0f);
  bank.SetAmplitude(0, 1.0f);
  bank.SetFrequency(1, 1500.0f);
  bank.SetAmplitude(1, 1.0f);
  bank.SetPan(0, 0.0f);  // hard left
  bank.SetPan(1, 1.0f);  // hard right
  bank.JumpToTargets();
  std::vector<float> l(8192), r(8192);
  bank.ProcessBlock(l, r);
  EXPECT_EQ(test::PeakBin(l), test::ExpectedBin(1000.0, 48000.0, 8192));
  EXPECT_EQ(test::PeakBin(r), test::ExpectedBin(1500.0, 48000.0, 8192));
  // Centred: each side is sqrt(1/2) of the partial, so L^2 + R^2 keeps the power.
  OscillatorBank centre(4, 2);
  centre.Init(48000.0f);
  centre.SetFrequency(2, 750.0f);
  centre.SetAmplitude(2, 1.0f);
  centre.JumpToTargets();
  std::vector<float> cl(256), cr(256);
  centre.ProcessBlock(cl, cr);
  float peak = 0.0f;
  for (std::size_t i = 0; i < cl.size(); ++i) {
    EXPECT_EQ(cl[i], cr[i]);
    peak = std::max(peak, std::fabs(cl[i]));
  }
  EXPECT_NEAR(peak, std::sqrt(0.5f), 1e-3f);
}

TEST(OscillatorBank, PartialAboveNyquistFadesInsteadOfAliasing) {
  OscillatorBank bank(8);
  bank.Init(48000.0f);
  bank.SetFrequency(0, 30000.0f);  // clamped to Nyquist, then muted
  bank.SetAmplitude(0, 1.0f);
  bank.SetFrequency(1, 1000.0f);
  bank.SetAmplitude(1, 0.5f);
  bank.JumpToTargets();
  const std::vector<float> x = Render(bank, 4096);
  // Only the 1 kHz partial sounds: the signal is bounded by its amplitude and peaks at 1 kHz.
  for (float s : x) ASSERT_LE(std::fabs(s), 0.5f + 1e-5f);
  EXPECT_EQ(test::PeakBin(x), test::ExpectedBin(1000.0, 48000.0, 4096));
  // A partial gliding up across Nyquist fades out and stays silent.
  OscillatorBank sweep(8);
  sweep.Init(48000.0f);
  sweep.SetFrequency(0, 20000.0f);
  sweep.SetAmplitude(0, 1.0f);
  sweep.JumpToTargets();
  sweep.SetFrequency(0, 50000.0f);
  Render(sweep, 2000);
  for (float s : Render(sweep, 1000)) ASSERT_EQ(s, 0.0f);
}

// Block-size invariance: the same events at the same samples give the same bits.
std::vector<float> RenderScenario(std::size_t block, int channels) {
  constexpr std::size_t kPartials = 100;
  constexpr std::size_t kTotal = 6000;
  OscillatorBank bank(kPartials, channels);
  bank.Init(48000.0f);
  bank.SetAmplitudeGlide(0.003f);
  bank.SetFrequencyGlide(0.02f);
  const std::vector<std::size_t> events = {0, 377, 1000, 1001, 2222, 4096, 5000};
  std::vector<float> left(kTotal), right(kTotal);
  int round = 0;
  test::RunInBlocks(
      kTotal, block, events,
      [&](std::size_t) {
        ++round;
        for (std::size_t i = 0; i < kPartials; ++i) {
          // Whole chunks fall silent and come back on alternate rounds (the skip path).
          const bool silent = ((i / 8) + round) % 3 == 0;
          bank.SetAmplitude(i, silent ? 0.0f : 0.01f * static_cast<float>((i * 7 + round) % 10));
          bank.SetFrequency(i, 50.0f + 37.0f * static_cast<float>(i) + 11.0f * round);
          bank.SetPan(i, static_cast<float>((i + round) % 5) / 4.0f);
        }
      },
      [&](std::size_t at, std::size_t n) {
        if (channels == 2) {
          bank.ProcessBlock(std::span(left).subspan(at, n), std::span(right).subspan(at, n));
        } else {
          bank.ProcessBlock(std::span(left).subspan(at, n));
        }
      });
  if (channels == 2) left.insert(left.end(), right.begin(), right.end());
  return left;
}

TEST(OscillatorBank, BlockSizeInvariantBitExact) {
  for (int channels : {1, 2}) {
    const std::vector<float> reference = RenderScenario(1, channels);
    float energy = 0.0f;
    for (float s : reference) energy += s * s;
    ASSERT_GT(energy, 1.0f);  // the scenario makes sound
    for (std::size_t block : {7u, 64u, 512u}) {
      const std::vector<float> x = RenderScenario(block, channels);
      ASSERT_EQ(x.size(), reference.size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_EQ(x[i], reference[i])
            << "block " << block << " channels " << channels << " at " << i;
      }
    }
  }
}

}  // namespace
}  // namespace msd::synth
