// Scenes of more than two channels through the command line (issue 31, "Many outputs"): a
// 16-channel render is a WAVE_FORMAT_EXTENSIBLE file with each oscillator of
// tests/cli/data/sixteen.toml on its own channel; `compare` of it against itself passes and
// with one channel changed fails, naming the channel, even when the 15 others would hide the
// change in the pooled figures; FLAC is refused past 8 channels; `check` keeps a WAV golden
// past 8.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include "fileformats/wav_reader.h"
#include "fileformats/wav_writer.h"
#include "tests/cli/cli_util.h"
#include "tests/cli/regression_util.h"

namespace msd::cli::test {
namespace {

constexpr int kChannels = 16;
const std::string kScene = std::string(MSD_CLI_DATA) + "/sixteen.toml";

// Channel k's oscillator (1-based), as tests/cli/data/sixteen.toml tunes it.
double OscillatorHz(int k) {
  return 150.0 + 100.0 * k;
}

// The frequency of a sine from its rising zero crossings over the whole channel.
double ZeroCrossingHz(const render::WavData& w, int channel) {
  int rising = 0, first = -1, last = -1;
  for (std::size_t f = 1; f < w.frames(); ++f) {
    const float a = w.interleaved[(f - 1) * w.channels + channel];
    const float b = w.interleaved[f * w.channels + channel];
    if (a < 0 && b >= 0) {
      if (first < 0) first = static_cast<int>(f);
      last = static_cast<int>(f);
      ++rising;
    }
  }
  return rising > 1 ? (rising - 1) * w.sampleRate / static_cast<double>(last - first) : 0.0;
}

// The mean of "; channel K differs: mean M dB" in a line of compare or check; -1 if absent.
double ChannelMeanDb(const std::string& out, int k) {
  const std::string key = "; channel " + std::to_string(k) + " differs: mean ";
  const std::size_t at = out.find(key);
  return at == std::string::npos ? -1.0 : std::stod(out.substr(at + key.size()));
}

// JSON without its spaces and line breaks (toml++ writes `"key" : value`, one a line).
std::string Compact(const std::string& json) {
  std::string out;
  for (char c : json)
    if (c != ' ' && c != '\n') out += c;
  return out;
}

class SixteenChannels : public ::testing::Test {
 protected:
  void SetUp() override {
    render_ = dir_.Path("sixteen.wav");
    const Result r = RunMsdsynth(dir_, "render '" + kScene + "' --float -o '" + render_ + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_NE(r.err.find(", 16 ch, 48000 Hz"), std::string::npos) << r.err;
  }
  // The render with channel `k` (1-based) times `factor`, as a float WAV.
  std::string WithChannelScaled(int k, float factor) {
    render::WavData w = render::ReadWav(render_);
    for (std::size_t f = 0; f < w.frames(); ++f) w.interleaved[f * w.channels + k - 1] *= factor;
    const std::string path = dir_.Path("changed" + std::to_string(k) + ".wav");
    render::WavFormat format;
    format.channels = w.channels;
    format.sample = render::WavSampleFormat::kFloat32;
    render::WriteWav(path, format, w.interleaved);
    return path;
  }
  ScratchDir dir_;
  std::string render_;
};

TEST_F(SixteenChannels, RenderIsWaveExtensibleWithEachOscillatorOnItsOwnChannel) {
  const std::string bytes = ReadFile(render_);
  ASSERT_GT(bytes.size(), 44u);
  ASSERT_EQ(bytes.substr(12, 4), "fmt ");
  const int tag = static_cast<unsigned char>(bytes[20]) | static_cast<unsigned char>(bytes[21])
                                                              << 8;
  EXPECT_EQ(tag, 0xFFFE) << "WAVE_FORMAT_EXTENSIBLE";
  const render::WavData w = render::ReadWav(render_);
  ASSERT_EQ(w.channels, kChannels);
  ASSERT_EQ(w.frames(), 48000u);
  for (int k = 1; k <= kChannels; ++k) {
    double peak = 0;
    for (std::size_t f = 0; f < w.frames(); ++f)
      peak = std::max(peak, std::fabs(static_cast<double>(w.interleaved[f * w.channels + k - 1])));
    // A 0.3 swing (its starting speed), 3 s of decay over this second: above 0.2.
    EXPECT_GT(peak, 0.2) << "channel " << k;
    EXPECT_LT(peak, 0.32) << "channel " << k;
    EXPECT_NEAR(ZeroCrossingHz(w, k - 1), OscillatorHz(k), 1.0) << "channel " << k;
  }
}

TEST_F(SixteenChannels, CompareWithItselfIsTheSame) {
  const Result r = RunMsdsynth(
      dir_, "compare '" + render_ + "' '" + render_ + "' --json '" + dir_.Path("same.json") + "'");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("same: mean 0 dB", 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("channel"), std::string::npos) << r.out;
  const std::string json = Compact(ReadFile(dir_.Path("same.json")));
  EXPECT_NE(json.find("\"channels_differing\":[]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"channel\":16,\"largest_bin_db\":0.0,\"mean_db\":0.0"), std::string::npos)
      << json;
}

TEST_F(SixteenChannels, OneChannelChangedFailsAndIsNamed) {
  // 2 dB on channel 7 alone: pooled over the 16 channels the mean is 2/16 dB and the worst
  // frame 2 dB, both within the tolerances (0.5 and 3 dB); channel 7's own mean is 2 dB.
  const std::string changed = WithChannelScaled(7, std::pow(10.0f, -2.0f / 20.0f));
  const std::string json = dir_.Path("differs.json");
  const Result r =
      RunMsdsynth(dir_, "compare '" + render_ + "' '" + changed + "' --json '" + json + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("differs: ", 0), 0u) << r.out;
  std::cout << "[compare] " << FirstLine(r.out) << "\n";
  EXPECT_NEAR(ChannelMeanDb(r.out, 7), 2.0, 0.05) << r.out;
  for (int k = 1; k <= kChannels; ++k) {
    if (k == 7) continue;
    EXPECT_EQ(r.out.find("channel " + std::to_string(k) + " differs"), std::string::npos) << r.out;
  }
  const std::string text = Compact(ReadFile(json));
  EXPECT_NE(text.find("\"channels_differing\":[7]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"channel\":7,"), std::string::npos) << text;
  // The pooled figures alone would have passed (before issue 31, `same`): within 0.5 and 3 dB.
  const Figures pooled = ParseLine(FirstLine(r.out));
  ASSERT_TRUE(pooled.parsed) << r.out;
  EXPECT_LT(pooled.mean, 0.5) << r.out;
  EXPECT_LT(pooled.worst, 3.0) << r.out;
}

TEST_F(SixteenChannels, FlacIsRefusedPastEightChannels) {
  const std::string flac = dir_.Path("sixteen.flac");
  const Result r = RunMsdsynth(dir_, "render '" + kScene + "' -o '" + flac + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, flac + ": FLAC holds at most 8 channels, the scene has 16 (write a .wav)\n");
  EXPECT_FALSE(std::filesystem::exists(flac));
}

TEST_F(SixteenChannels, CheckKeepsAWavGoldenPastEightChannels) {
  const std::string cases = dir_.Path("cases");
  std::filesystem::create_directories(cases);
  dir_.Write("cases/sixteen.check.toml", "scene = \"" + kScene + "\"\n");
  Result r = RunMsdsynth(dir_, "check '" + cases + "' --update");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("sixteen: updated sixteen.golden.wav (it had none)"), std::string::npos)
      << r.out;
  const render::WavData golden = render::ReadWav(cases + "/sixteen.golden.wav");
  EXPECT_EQ(golden.channels, kChannels);
  r = RunMsdsynth(dir_, "check '" + cases + "' --junit '" + dir_.Path("j.xml") + "'");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("sixteen: same: mean ", 0), 0u) << r.out;
  // Channel 12 of the golden 2 dB down: the case fails, and its JUnit failure names it.
  render::WavData quieter = golden;
  for (std::size_t f = 0; f < quieter.frames(); ++f)
    quieter.interleaved[f * kChannels + 11] *= std::pow(10.0f, -2.0f / 20.0f);
  render::WavFormat format;
  format.channels = kChannels;
  render::WriteWav(cases + "/sixteen.golden.wav", format, quieter.interleaved);
  r = RunMsdsynth(dir_, "check '" + cases + "' --junit '" + dir_.Path("j.xml") + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NEAR(ChannelMeanDb(r.out, 12), 2.0, 0.05) << r.out;
  EXPECT_NE(ReadFile(dir_.Path("j.xml")).find("channel 12 differs"), std::string::npos);
}

// A .mdl model of N oscillators, each mass k on a spring to the ground with its own stiffness,
// pushed by the default note (frcInput) and heard by its own posOutput: N channels.
std::string OscillatorsMdl(int n) {
  std::string text = "@g ground 0.\n";
  for (int k = 0; k < n; ++k) {
    const std::string m = "@m" + std::to_string(k);
    text += m + " mass 1. 0. 0.\n";
    text += "@l" + std::to_string(k) + " springDamper @g " + m + " " +
            std::to_string(0.001 * (k + 1)) + " 0.00001\n";
    text += "@i" + std::to_string(k) + " frcInput " + m + "\n";
    text += "@o" + std::to_string(k) + " posOutput " + m + "\n";
  }
  return text;
}

TEST(MdlChannels, SixtyFourOutputsAreSixtyFourChannelsAndASixtyFifthIsRefused) {
  ScratchDir dir;
  const std::string mdl = dir.Write("wide.mdl", OscillatorsMdl(64));
  const std::string wav = dir.Path("wide.wav");
  Result r = RunMsdsynth(dir, "render '" + mdl + "' --seconds 0.5 --float -o '" + wav + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const render::WavData w = render::ReadWav(wav);
  ASSERT_EQ(w.channels, 64);
  for (int c = 0; c < 64; ++c) {
    double peak = 0;
    for (std::size_t f = 0; f < w.frames(); ++f)
      peak = std::max(peak, std::fabs(static_cast<double>(w.interleaved[f * 64 + c])));
    EXPECT_GT(peak, 0.0) << "channel " << c + 1 << " is silent";
  }
  // Channel k's oscillator is its own: the stiffer ones ring faster (more zero crossings).
  EXPECT_LT(ZeroCrossingHz(w, 0), ZeroCrossingHz(w, 63));
  const std::string wider = dir.Write("wider.mdl", OscillatorsMdl(65));
  r = RunMsdsynth(dir, "render '" + wider + "' -o '" + dir.Path("wider.wav") + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("more than 64 outputs"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("wider.wav")));
}

}  // namespace
}  // namespace msd::cli::test
