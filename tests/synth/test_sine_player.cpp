// SinePlayer: the plain-sine comparison of fig. 5.7 (bottom).
#include "synth/sine_player.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "block_runner.h"
#include "spectrum.h"

namespace msd::synth {
namespace {

constexpr float kSineRate = 48000.0f;

std::vector<float> Render(SinePlayer& p, std::size_t n) {
  std::vector<float> out(n);
  p.ProcessBlock(out);
  return out;
}

float Peak(const std::vector<float>& x) {
  float m = 0.0f;
  for (float s : x) m = std::max(m, std::fabs(s));
  return m;
}

TEST(SinePlayer, NoteSoundsAtItsTemperedPitch) {
  for (int note : {45, 60, 69, 100}) {
    SinePlayer player(4);
    player.Init(kSineRate);
    player.NoteOn(note, 100);
    Render(player, 4800);
    const double hz = 440.0 * std::pow(2.0, (note - 69) / 12.0);
    EXPECT_NEAR(test::PeakFrequency(Render(player, 32768), kSineRate), hz, 1e-3 * hz) << note;
  }
}

TEST(SinePlayer, EnvelopeFollowsVelocityAndRelease) {
  SinePlayer player(4);
  player.Init(kSineRate);
  player.SetEnvelope({.attack = 0.01f, .decay = 0.05f, .sustain = 0.5f, .release = 0.1f});
  player.NoteOn(69, 127);
  // Linear 10 ms attack to 1 (velocity 127): at most 0.5 in the first 5 ms, near 1 at 10 ms.
  const float firstHalf = Peak(Render(player, 240));
  EXPECT_LE(firstHalf, 0.501f);
  EXPECT_GE(firstHalf, 0.4f);
  EXPECT_NEAR(Peak(Render(player, 360)), 1.0f, 0.03f);
  Render(player, 4800);
  EXPECT_NEAR(Peak(Render(player, 480)), 0.5f, 0.01f);  // sustain
  player.NoteOff(69);
  EXPECT_EQ(player.ActiveVoices(), 1);
  Render(player, 4800);  // 100 ms release
  EXPECT_EQ(player.ActiveVoices(), 0);
  for (float s : Render(player, 480)) ASSERT_EQ(s, 0.0f);
  player.NoteOn(69, 64);
  Render(player, 4800);
  EXPECT_NEAR(Peak(Render(player, 480)), 0.5f * 64.0f / 127.0f, 0.01f);
}

TEST(SinePlayer, NoClicksOnNoteOnOffAndSteal) {
  SinePlayer player(2);
  player.Init(kSineRate);
  std::vector<float> out;
  const int notes[] = {60, 64, 67, 72, 60, 76};  // more notes than voices: steals
  for (int note : notes) {
    player.NoteOn(note, 127);
    const std::vector<float> part = Render(player, 700);
    out.insert(out.end(), part.begin(), part.end());
    player.NoteOff(note - 0);
  }
  float worst = 0.0f;
  for (std::size_t i = 1; i < out.size(); ++i)
    worst = std::max(worst, std::fabs(out[i] - out[i - 1]));
  // Two voices at most, top note 659 Hz: sine slope plus the 0.5 ms attack (1/24 per sample).
  const double bound = 2.0 * (2.0 * std::sin(M_PI * 659.3 / kSineRate) + 1.0 / 24.0);
  EXPECT_LE(worst, bound);
  EXPECT_LE(player.ActiveVoices(), 2);
}

TEST(SinePlayer, PolyphonyIsFixed) {
  SinePlayer player(8);
  player.Init(kSineRate);
  for (int n = 40; n < 80; ++n) player.NoteOn(n, 90);
  EXPECT_EQ(player.ActiveVoices(), 8);
  for (float s : Render(player, 2048)) ASSERT_LE(std::fabs(s), 8.0f);
}

std::vector<float> Scenario(std::size_t block) {
  SinePlayer player(4);
  player.Init(kSineRate);
  std::vector<float> out(9000);
  const std::vector<std::size_t> events = {0, 100, 1234, 3000, 3001, 7000};
  int i = 0;
  test::RunInBlocks(
      out.size(), block, events,
      [&](std::size_t) {
        ++i;
        player.NoteOn(50 + 5 * i, 30 + 15 * i);
        if (i > 2) player.NoteOff(50 + 5 * (i - 2));
      },
      [&](std::size_t at, std::size_t n) { player.ProcessBlock(std::span(out).subspan(at, n)); });
  return out;
}

TEST(SinePlayer, BlockSizeInvariantBitExact) {
  const std::vector<float> reference = Scenario(1);
  EXPECT_GT(Peak(reference), 0.1f);
  for (std::size_t block : {7u, 64u, 512u}) EXPECT_EQ(Scenario(block), reference) << block;
}

}  // namespace
}  // namespace msd::synth
