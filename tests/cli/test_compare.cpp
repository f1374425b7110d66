// `msdsynth compare`: it must say `differs`, at the right time and frequency, for each small
// musical change of a real render (a semitone, a swapped mapping, 1 dB of gain, one missing
// partial, swapped channels), `same` below the tolerance, and exit 2 on a broken file.
// The renders are 3 s of the additive preset (mass 25 is thrown at t = 1 s; silence before).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tests/cli/cli_util.h"
#include "tests/cli/regression_util.h"

namespace msd::cli::test {
namespace {

constexpr double kBinHz = 48000.0 / 4096;  // the default FFT's bin spacing

class Compare : public ::testing::Test {
 protected:
  void SetUp() override { base_ = RenderScene(dir_, "base", AdditiveScene()); }

  // Compares base with the render of a changed scene, or with another file.
  Result Against(const std::string& candidate, const std::string& extra = "") {
    return RunMsdsynth(dir_, "compare '" + base_ + "' '" + candidate + "' " + extra);
  }
  Figures Differs(const std::string& candidate) {
    const Result r = Against(candidate);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const Figures f = ParseLine(FirstLine(r.out));
    EXPECT_TRUE(f.parsed) << "not the contract's first line: " << r.out;
    EXPECT_FALSE(f.same) << r.out;
    EXPECT_EQ(r.out.rfind("differs: ", 0), 0u) << r.out;
    std::cout << "[compare] " << FirstLine(r.out) << "\n";
    return f;
  }

  ScratchDir dir_;
  std::string base_;
};

TEST_F(Compare, IdenticalRendersAreTheSame) {
  const Result r = Against(RenderScene(dir_, "again", AdditiveScene()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("same: mean 0 dB (tolerance 0.5), worst frame 0 dB at ", 0), 0u) << r.out;
}

TEST_F(Compare, PartialsUpASemitoneDiffer) {
  std::string up = "frequencies = [";
  for (int i = 1; i <= 16; ++i)
    up += std::to_string(110.0 * i * std::pow(2.0, 1.0 / 12.0)) + (i < 16 ? ", " : "]");
  const Figures f = Differs(RenderScene(
      dir_, "semitone",
      AdditiveScene("frequencies = [110, 220, 330, 440, 550, 660, 770, 880, 990, 1100, 1210, "
                    "1320, 1430, 1540, 1650, 1760]",
                    up)));
  EXPECT_GT(f.mean, 10.0);
  EXPECT_GE(f.worstSeconds, 1.0);  // the sound starts at 1 s
  // The largest deviation sits on a partial, at its old or its new frequency.
  const double harmonic = f.largestHz / 110.0;
  const double shifted = harmonic / std::pow(2.0, 1.0 / 12.0);
  EXPECT_TRUE(std::fabs(harmonic - std::round(harmonic)) * 110.0 < kBinHz ||
              std::fabs(shifted - std::round(shifted)) * 110.0 * 1.06 < kBinHz)
      << f.largestHz;
}

TEST_F(Compare, SwappedMappingDiffersWhenTheThrowStarts) {
  // Masses 25 and 22 swap their x partials: the thrown mass sounds at 330 Hz, not 110 Hz.
  const Figures f = Differs(
      RenderScene(dir_, "swapped",
                  AdditiveScene("axis = \"x\"\nmass = [25, 22,", "axis = \"x\"\nmass = [22, 25,")));
  EXPECT_GE(f.worstSeconds, 1.0);
  EXPECT_LE(f.worstSeconds, 1.2);  // right at the throw
  EXPECT_NEAR(f.largestHz, 110.0, kBinHz);
  EXPECT_GT(f.worst, 20.0);
}

TEST_F(Compare, OneDecibelOfGainDiffers) {
  const Figures f = Differs(RenderScene(
      dir_, "gain",
      AdditiveScene("gain = 0.6", "gain = " + std::to_string(0.6 * std::pow(10.0, 0.05)))));
  EXPECT_NEAR(f.mean, 1.0, 0.02);
  EXPECT_NEAR(f.worst, 1.0, 0.05);
  EXPECT_GE(f.worstSeconds, 1.0);
}

TEST_F(Compare, OneMissingPartialDiffersAtItsFrequency) {
  // The y map without mass 22: its y partial, 440 Hz, never sounds.
  const Figures f = Differs(RenderScene(
      dir_, "missing",
      AdditiveScene("axis = \"y\"\nmass = [25, 22, 28, 19, 15, 11, 7, 3]\nindex = [1, 3, 5,",
                    "axis = \"y\"\nmass = [25, 28, 19, 15, 11, 7, 3]\nindex = [1, 5,")));
  EXPECT_NEAR(f.largestHz, 440.0, kBinHz);
  EXPECT_GT(f.largest, 40.0);
  EXPECT_GE(f.worstSeconds, 1.0);
}

TEST_F(Compare, SwappedChannelsDiffer) {
  // Stereo, even partials left and odd ones right; sox swaps the channels. The mono mixes are
  // the same: only a per-channel comparison sees it.
  std::string text = AdditiveScene("channels = 1", "channels = 2");
  text.replace(text.find("frequencies = ["), 15,
               "pans = [-1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1]\nfrequencies = [");
  const std::string left = RenderScene(dir_, "lr", text);
  const std::string swapped = dir_.Path("rl.wav");
  ASSERT_EQ(Sox("'" + left + "' '" + swapped + "' remix 2 1"), 0);
  const Result r = RunMsdsynth(dir_, "compare '" + left + "' '" + swapped + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const Figures f = ParseLine(FirstLine(r.out));
  ASSERT_TRUE(f.parsed) << r.out;
  EXPECT_GT(f.mean, 10.0);
  EXPECT_GE(f.worstSeconds, 1.0);
  // A partial's frequency: a multiple of 110 Hz.
  EXPECT_NEAR(f.largestHz / 110.0, std::round(f.largestHz / 110.0), kBinHz / 110.0);
  // Their mono mixes are the same.
  const std::string monoA = dir_.Path("a.wav"), monoB = dir_.Path("b.wav");
  ASSERT_EQ(Sox("'" + left + "' '" + monoA + "' remix 1v0.5,2v0.5"), 0);
  ASSERT_EQ(Sox("'" + swapped + "' '" + monoB + "' remix 1v0.5,2v0.5"), 0);
  EXPECT_EQ(RunMsdsynth(dir_, "compare '" + monoA + "' '" + monoB + "'").status, 0);
}

TEST_F(Compare, BelowTheToleranceIsTheSame) {
  // 0.1 dB of gain, and 16-bit storage (no dither): both well under 0.5 dB.
  const std::string quieter = dir_.Path("quieter.wav"), pcm16 = dir_.Path("pcm16.wav");
  ASSERT_EQ(Sox("'" + base_ + "' '" + quieter + "' vol 0.1dB"), 0);
  ASSERT_EQ(Sox("-D '" + base_ + "' -b 16 '" + pcm16 + "'"), 0);
  for (const std::string& candidate : {quieter, pcm16}) {
    const Result r = Against(candidate);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    const Figures f = ParseLine(FirstLine(r.out));
    EXPECT_TRUE(f.same) << r.out;
    EXPECT_LT(f.mean, 0.15) << r.out;
  }
  // A tolerance tighter than the change makes the 0.1 dB differ.
  EXPECT_EQ(Against(quieter, "--tolerance-db 0.05").status, 1);
}

TEST_F(Compare, TruncatedOrMalformedFilesExit2) {
  const std::string flac = dir_.Path("base.flac"), cut = dir_.Path("cut.flac");
  ASSERT_EQ(Sox("'" + base_ + "' -b 24 '" + flac + "'"), 0);
  const std::string bytes = ReadFile(flac);
  dir_.Write("cut.flac", bytes.substr(0, bytes.size() / 2));
  Result r = RunMsdsynth(dir_, "compare '" + cut + "' '" + base_ + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(cut + ": truncated"), std::string::npos) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;

  dir_.Write("junk.wav", "RIFF not really");
  r = RunMsdsynth(dir_, "compare '" + dir_.Path("junk.wav") + "' '" + base_ + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("junk.wav: cannot read"), std::string::npos) << r.err;
}

TEST_F(Compare, RatesOrChannelsThatDifferExit2AndLengthsExit1) {
  const std::string r44 = dir_.Path("r44.wav"), st = dir_.Path("st.wav"), cut = dir_.Path("c.wav");
  ASSERT_EQ(Sox("'" + base_ + "' -r 44100 '" + r44 + "'"), 0);
  ASSERT_EQ(Sox("'" + base_ + "' '" + st + "' remix 1 1"), 0);
  ASSERT_EQ(Sox("'" + base_ + "' '" + cut + "' trim 0 2.5"), 0);
  Result r = Against(r44);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("sample rates differ"), std::string::npos) << r.err;
  r = Against(st);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("channel counts differ"), std::string::npos) << r.err;
  r = Against(cut);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out.rfind("differs: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("lengths differ: 144000 frames"), std::string::npos) << r.out;
}

TEST_F(Compare, WritesThePictureAndTheJson) {
  const std::string gain = RenderScene(dir_, "g", AdditiveScene("gain = 0.6", "gain = 0.7"));
  const std::string png = dir_.Path("diff.png"), json = dir_.Path("diff.json");
  const Result r = Against(gain, "--png '" + png + "' --json '" + json + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(ReadFile(png).substr(1, 3), "PNG");
  const std::string text = ReadFile(json);
  const Figures f = ParseLine(r.out);
  for (const char* key : {"\"result\" : \"differs\"", "\"mean_db\"", "\"tolerance_db\" : 0.5",
                          "\"worst_frame_db\"", "\"worst_frame_seconds\"",
                          "\"frame_tolerance_db\" : 3", "\"largest_bin_db\"", "\"largest_bin_hz\"",
                          "\"per_second\"", "\"per_octave\"", "\"from_hz\"", "\"from_seconds\""})
    EXPECT_NE(text.find(key), std::string::npos) << key << " missing from " << text;
  EXPECT_FALSE(std::filesystem::exists(png + ".tmp"));
  EXPECT_TRUE(f.parsed);
}

}  // namespace
}  // namespace msd::cli::test
