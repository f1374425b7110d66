// Sound-file loader: resampling keeps pitch, channels survive, bad files give one clear error.
#include "synth/io/sound_file.h"

#include <gtest/gtest.h>
#include <sndfile.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "spectrum.h"

namespace msd::synth {
namespace {

namespace fs = std::filesystem;

class SoundFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("msd_synth_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes interleaved frames with libsndfile; format e.g. SF_FORMAT_WAV | SF_FORMAT_FLOAT.
  fs::path Write(const std::string& name, const std::vector<float>& samples, int channels, int rate,
                 int format) {
    const fs::path path = dir_ / name;
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = channels;
    info.format = format;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    EXPECT_NE(f, nullptr) << sf_strerror(nullptr);
    sf_writef_float(f, samples.data(), static_cast<sf_count_t>(samples.size() / channels));
    sf_close(f);
    return path;
  }

  fs::path dir_;
};

std::vector<float> Sine(double hz, int rate, std::size_t frames, int channels) {
  std::vector<float> s(frames * channels);
  for (std::size_t i = 0; i < frames; ++i) {
    for (int c = 0; c < channels; ++c) {
      // Channel c at (c + 1) times the frequency, so channels are told apart.
      s[i * channels + c] =
          0.5f * static_cast<float>(std::sin(2.0 * M_PI * hz * (c + 1) * i / rate));
    }
  }
  return s;
}

TEST_F(SoundFileTest, ResampledSourceKeepsItsPitch) {
  const fs::path path = Write("sine44k.wav", Sine(1000.0, 44100, 44100, 1), 1, 44100,
                              SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  for (ResampleQuality q : {ResampleQuality::kBest, ResampleQuality::kMedium}) {
    const SoundBuffer b = LoadSoundFile(path, 48000.0f, q);
    EXPECT_EQ(b.sampleRate, 48000.0f);
    EXPECT_EQ(b.channels, 1);
    EXPECT_NEAR(static_cast<double>(b.frames), 48000.0, 2.0);  // one second stays one second
    ASSERT_EQ(b.samples.size(), b.frames);
    // Relabelling the rate without resampling would put it at 1088 Hz.
    std::vector<float> mid(b.samples.begin() + 4000, b.samples.begin() + 4000 + 32768);
    EXPECT_NEAR(test::PeakFrequency(mid, 48000.0), 1000.0, 0.5);
    float peak = 0.0f;
    for (float s : mid) peak = std::max(peak, std::fabs(s));
    EXPECT_NEAR(peak, 0.5f, 0.01f);
  }
}

TEST_F(SoundFileTest, StereoFlacAndAiffKeepTheirChannels) {
  const std::vector<float> samples = Sine(500.0, 48000, 16384, 2);
  for (const auto& [name, format] : {std::pair{"s.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_24},
                                     std::pair{"s.aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_24}}) {
    const SoundBuffer b = LoadSoundFile(Write(name, samples, 2, 48000, format), 48000.0f);
    ASSERT_EQ(b.channels, 2);
    ASSERT_EQ(b.frames, 16384u);
    for (std::size_t i = 0; i < samples.size(); ++i) ASSERT_NEAR(b.samples[i], samples[i], 1e-6f);
  }
}

TEST_F(SoundFileTest, MissingFileNamesTheFile) {
  const fs::path path = dir_ / "sounds" / "x.wav";
  try {
    LoadSoundFile(path, 48000.0f);
    FAIL() << "no error";
  } catch (const SoundFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path.string() + ": cannot open sound file: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST_F(SoundFileTest, CorruptFileNamesTheFile) {
  const fs::path path = dir_ / "corrupt.wav";
  {
    std::ofstream f(path, std::ios::binary);
    f << "RIFF\x10\x00\x00\x00WAVEjunkjunkjunk this is not audio";
  }
  try {
    LoadSoundFile(path, 48000.0f);
    FAIL() << "no error";
  } catch (const SoundFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
  }
}

TEST_F(SoundFileTest, MoreThanTwoChannelsIsRefused) {
  const fs::path path =
      Write("three.wav", std::vector<float>(300, 0.1f), 3, 48000, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  EXPECT_THROW(
      {
        try {
          LoadSoundFile(path, 48000.0f);
        } catch (const SoundFileError& e) {
          EXPECT_NE(std::string(e.what()).find("3 channels"), std::string::npos) << e.what();
          throw;
        }
      },
      SoundFileError);
}

// Issue 11: a source at 1 Hz made the resampler allocate 7.7 GB; rates and lengths are bounded
// from the header before anything is read or allocated.
std::string LoadError(const fs::path& path) {
  try {
    LoadSoundFile(path, 48000.0f);
  } catch (const SoundFileError& e) {
    return e.what();
  }
  return "";
}

TEST_F(SoundFileTest, RateOutsideTheLimitsIsRefused) {
  const auto pcm = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  EXPECT_NE(LoadError(Write("1hz.wav", std::vector<float>(100, 0.1f), 1, 1, pcm))
                .find("sample rate 1 Hz is outside 8000 to 384000 Hz"),
            std::string::npos);
  EXPECT_NE(LoadError(Write("fast.wav", std::vector<float>(100, 0.1f), 1, 400000, pcm))
                .find("sample rate 400000 Hz"),
            std::string::npos);
  EXPECT_EQ(LoadError(Write("ok.wav", std::vector<float>(100, 0.1f), 1, 8000, pcm)), "");
}

TEST_F(SoundFileTest, MoreThanTenMinutesIsRefused) {
  const auto pcm = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  const std::string e =
      LoadError(Write("long.wav", std::vector<float>(600 * 8000 + 1, 0.0f), 1, 8000, pcm));
  EXPECT_NE(e.find("last more than 10 minutes"), std::string::npos) << e;
}

}  // namespace
}  // namespace msd::synth
