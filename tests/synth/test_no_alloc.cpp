// No allocation after Init (issue 3: sizes on the audio path are fixed at construction):
// every unit processes many blocks with parameter changes while global operator new is
// counting.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "alloc_counter.h"
#include "synth/evolving_scale.h"
#include "synth/granular.h"
#include "synth/oscillator_bank.h"
#include "synth/sine_player.h"

namespace msd::synth {
namespace {

TEST(NoAllocation, CounterSeesAllocations) {
  // Without this, a broken counter would make the test below pass vacuously.
  test::StartCountingAllocations();
  auto p = std::make_unique<std::vector<float>>(100);
  const std::size_t count = test::StopCountingAllocations();
  EXPECT_GE(count, 2u);
}

TEST(NoAllocation, UnitsDoNotAllocateAfterInit) {
  constexpr float kRate = 48000.0f;
  OscillatorBank mono(1024);
  OscillatorBank stereo(300, 2);
  Granular granular;
  EvolvingScale scale(2);
  SinePlayer player(16);
  std::vector<float> source(2 * 48000);
  for (std::size_t i = 0; i < source.size(); ++i)
    source[i] = std::sin(0.01f * static_cast<float>(i));
  std::vector<float> l(512), r(512);
  mono.Init(kRate);
  stereo.Init(kRate);
  granular.Init(kRate);
  scale.Init(kRate);
  player.Init(kRate);

  test::StartCountingAllocations();
  granular.SetSource(source.data(), 48000, 2);
  const std::size_t blocks[] = {1, 7, 64, 512, 100};
  for (int round = 0; round < 400; ++round) {
    const std::size_t n = blocks[round % 5];
    const float f = static_cast<float>(round);
    for (std::size_t i = 0; i < 1024; ++i) {
      mono.SetAmplitude(i, round % 7 == 0 ? 0.0f : 0.001f * static_cast<float>(i % 13));
      mono.SetFrequency(i, 30.0f + 20.0f * static_cast<float>(i) + f);
    }
    for (std::size_t i = 0; i < 300; ++i) {
      stereo.SetAmplitude(i, 0.002f);
      stereo.SetFrequency(i, 100.0f + 50.0f * static_cast<float>(i));
      stereo.SetPan(i, static_cast<float>(round % 3) / 2.0f);
    }
    mono.SetAmplitudeGlide(0.001f * static_cast<float>(round % 5));
    granular.SetDensity(50.0f + f);
    granular.SetGrainLength(0.01f + 0.001f * static_cast<float>(round % 50));
    granular.SetPitch(0.5f + 0.01f * static_cast<float>(round % 100));
    granular.SetPositionJitter(0.1f);
    granular.SetTimingJitter(0.3f);
    granular.SetWindow(round % 2 ? GrainWindow::kTriangle : GrainWindow::kHann);
    for (int h = 0; h < 8; ++h) {
      granular.SetHeadPosition(h, static_cast<float>((h + round) % 10) / 10.0f);
      granular.SetHeadGain(h, 0.1f);
    }
    scale.SetTonicMidi(48.0f + static_cast<float>(round % 24));
    for (int k = 0; k < 13; ++k) scale.SetAmplitude(k, std::sin(0.1f * f + k));
    player.NoteOn(40 + round % 40, 100);
    if (round > 3) player.NoteOff(40 + (round - 3) % 40);

    std::span<float> left(l.data(), n), right(r.data(), n);
    mono.ProcessBlock(left);
    stereo.ProcessBlock(left, right);
    stereo.ProcessBlock(left);
    granular.ProcessBlock(left, right);
    granular.ProcessBlock(left);
    scale.ProcessBlock(left, right);
    player.ProcessBlock(left);
    player.ProcessBlock(left, right);
  }
  const std::size_t count = test::StopCountingAllocations();
  EXPECT_EQ(count, 0u);
  EXPECT_GT(granular.ActiveGrains(), 0u);  // the granular path really ran
}

}  // namespace
}  // namespace msd::synth
