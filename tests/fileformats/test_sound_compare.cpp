// Sound files compared channel by channel (fileformats/sound_compare.h) and the goldens' FLAC:
// swapped channels differ even when the mono mixes agree, the figures point at the change,
// and 24-bit FLAC round-trips within the 24-bit grid.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/colormap.h"
#include "fileformats/render_error.h"
#include "fileformats/sound_compare.h"
#include "fileformats/wav_reader.h"
#include "fileformats/wav_writer.h"
#include "tests/fileformats/test_util.h"

namespace msd::render {
namespace {

constexpr int kCompareRate = 48000;

// Two channels: a 440 Hz sine on the left, 880 Hz on the right (or swapped).
WavData Stereo(bool swapped, double seconds = 1.0) {
  const int n = static_cast<int>(seconds * kCompareRate);
  const std::vector<float> a = test::Sine(440.0, 0.5, kCompareRate, n);
  const std::vector<float> b = test::Sine(880.0, 0.5, kCompareRate, n);
  WavData w;
  w.sampleRate = kCompareRate;
  w.channels = 2;
  for (int i = 0; i < n; ++i) {
    w.interleaved.push_back(swapped ? b[i] : a[i]);
    w.interleaved.push_back(swapped ? a[i] : b[i]);
  }
  return w;
}

TEST(SoundCompare, IdenticalIsSame) {
  const SoundComparison c = CompareSounds(Stereo(false), Stereo(false));
  EXPECT_TRUE(c.same) << c.Line();
  EXPECT_EQ(c.metric.meanAbsDb, 0.0);
  EXPECT_EQ(c.Line().rfind("same: mean 0 dB (tolerance 0.5), worst frame 0 dB at ", 0), 0u);
}

TEST(SoundCompare, SwappedChannelsDifferThoughTheMonoMixesAgree) {
  const WavData a = Stereo(false), b = Stereo(true);
  EXPECT_EQ(MixToMono(a), MixToMono(b));
  const SoundComparison c = CompareSounds(a, b);
  EXPECT_FALSE(c.same);
  EXPECT_GT(c.metric.meanAbsDb, 10.0) << c.Line();
  const double hz = c.largestHz;
  EXPECT_TRUE(std::fabs(hz - 440.0) < 24.0 || std::fabs(hz - 880.0) < 24.0) << c.Line();
}

TEST(SoundCompare, MaxHzKeepsTheBand) {
  // Above 600 Hz only: the 440 Hz left channel is out of the band, so a change there is not
  // seen; the 880 Hz right channel is kept.
  WavData b = Stereo(false);
  for (std::size_t i = 0; i < b.interleaved.size(); i += 2) b.interleaved[i] *= 0.5f;
  SoundCompareOptions o;
  o.maxHz = 600.0;
  EXPECT_FALSE(CompareSounds(Stereo(false), b, o).same);
  EXPECT_EQ(CompareSounds(Stereo(false), b, o).reference.front().bins(),
            static_cast<int>(600.0 / (48000.0 / 4096)) + 1);
}

TEST(SoundCompare, LengthsRatesAndChannels) {
  const SoundComparison c = CompareSounds(Stereo(false, 1.0), Stereo(false, 0.5));
  EXPECT_TRUE(c.lengthsDiffer);
  EXPECT_TRUE(c.metric.passed);  // the shorter half is the same...
  EXPECT_FALSE(c.same);          // ...but the lengths differ
  WavData r44 = Stereo(false);
  r44.sampleRate = 44100;
  EXPECT_THROW(CompareSounds(Stereo(false), r44), std::invalid_argument);
  WavData mono;
  mono.sampleRate = kCompareRate;
  mono.channels = 1;
  mono.interleaved = test::Sine(440.0, 0.5, kCompareRate, kCompareRate);
  EXPECT_THROW(CompareSounds(Stereo(false), mono), std::invalid_argument);
}

TEST(SoundCompare, PerSecondFindsTheTime) {
  // The right channel drops by 6 dB in the second half-second of a 2 s sound.
  const WavData a = Stereo(false, 2.0);
  WavData b = a;
  for (std::size_t f = kCompareRate + kCompareRate / 2; f < b.frames(); ++f)
    b.interleaved[2 * f + 1] *= 0.5f;
  const SoundComparison c = CompareSounds(a, b);
  ASSERT_EQ(c.perSecond.size(), 3u);  // frames at 0..2 s
  EXPECT_LT(c.perSecond[0].largestDb, 0.01);
  EXPECT_GT(c.perSecond[1].largestDb, 5.0);
  EXPECT_GE(c.worstSeconds, 1.45);
}

TEST(SoundCompare, PerOctaveFindsTheBand) {
  // The right channel (880 Hz) 6 dB down throughout: the 880 Hz octave moves by 6 dB. The
  // 440 Hz octave holds the left channel's unchanged sine, and only the onset's and the end's
  // broadband edges of the right channel: its mean stays small.
  const WavData a = Stereo(false, 2.0);
  WavData b = a;
  for (std::size_t f = 0; f < b.frames(); ++f) b.interleaved[2 * f + 1] *= 0.5f;
  const SoundComparison c = CompareSounds(a, b);
  double band440 = -1, band880 = -1;
  for (const DeviationSpan& d : c.perOctave) {
    if (d.lo <= 440.0 && 440.0 < d.hi) band440 = d.meanDb;
    if (d.lo <= 880.0 && 880.0 < d.hi) band880 = d.meanDb;
  }
  EXPECT_GE(band440, 0.0);
  EXPECT_LT(band440, 1.0);
  EXPECT_GT(band880, 4.0);
  EXPECT_EQ(c.metric.largestChannel, 1);
}

TEST(Flac, Pcm24RoundTripAndFloatRefused) {
  test::ScratchDir dir;
  const std::string path = dir.Path("g.flac");
  const WavData a = Stereo(false, 0.25);
  WavFormat f;
  f.sampleRate = kCompareRate;
  f.channels = 2;
  f.container = SoundContainer::kFlac;
  WriteWav(path, f, a.interleaved);
  const WavData back = ReadWav(path);
  ASSERT_EQ(back.channels, 2);
  ASSERT_EQ(back.interleaved.size(), a.interleaved.size());
  for (std::size_t i = 0; i < a.interleaved.size(); ++i)
    ASSERT_NEAR(back.interleaved[i], a.interleaved[i], 1.5 / 8388608.0) << i;
  // The same samples give the same bytes.
  const std::string again = dir.Path("h.flac");
  WriteWav(again, f, a.interleaved);
  EXPECT_EQ(test::ReadBytes(path), test::ReadBytes(again));
  f.sample = WavSampleFormat::kFloat32;
  EXPECT_THROW(WriteWav(dir.Path("f.flac"), f, a.interleaved), RenderError);
}

TEST(Colormap, DivergingIsWhiteAtZeroAndRedWhereTheReferenceIsLouder) {
  const Rgb zero = DivergingColour(0.0f), plus = DivergingColour(1.0f),
            minus = DivergingColour(-1.0f);
  EXPECT_EQ(zero.r, zero.g);
  EXPECT_GT(zero.r, 240);
  EXPECT_GT(plus.r, plus.b);
  EXPECT_GT(minus.b, minus.r);
}

}  // namespace
}  // namespace msd::render
