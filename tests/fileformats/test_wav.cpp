// WAV writing and reading: exact round trips, deterministic bytes, atomic output.

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "fileformats/render_error.h"
#include "fileformats/wav_reader.h"
#include "fileformats/wav_writer.h"
#include "tests/fileformats/test_util.h"

namespace msd::render {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// Stereo test frames covering full scale, tiny values and the 24-bit grid.
std::vector<float> TestFrames() {
  std::vector<float> left = test::Noise(0.3, 3000, 7);
  std::vector<float> right = test::Sine(441.0, 0.99, 44100.0, 3000);
  std::vector<float> out;
  for (int i = 0; i < 3000; ++i) {
    out.push_back(std::clamp(left[i], -1.0f, 1.0f));
    out.push_back(right[i]);
  }
  out[0] = 1.0f;
  out[1] = -1.0f;
  out[2] = 1e-30f;
  out[3] = -3.0f / 8388608.0f;
  return out;
}

TEST(Wav, FloatRoundTripIsBitExact) {
  ScratchDir dir;
  const std::string path = dir.Path("f.wav");
  std::vector<float> frames = TestFrames();
  frames[4] = 1.75f;  // float files keep out-of-range values
  WriteWav(path, {44100, 2, WavSampleFormat::kFloat32}, frames);
  const WavData back = ReadWav(path);
  EXPECT_EQ(back.sampleRate, 44100);
  EXPECT_EQ(back.channels, 2);
  ASSERT_EQ(back.interleaved.size(), frames.size());
  EXPECT_EQ(back.frames(), 3000u);
  EXPECT_EQ(std::memcmp(back.interleaved.data(), frames.data(), frames.size() * sizeof(float)), 0);
}

TEST(Wav, Pcm24RoundTripIsWithinOneLsb) {
  ScratchDir dir;
  const std::string path = dir.Path("i.wav");
  const std::vector<float> frames = TestFrames();
  WriteWav(path, {48000, 2}, frames);  // 24-bit is the default
  const WavData back = ReadWav(path);
  EXPECT_EQ(back.sampleRate, 48000);
  ASSERT_EQ(back.interleaved.size(), frames.size());
  const double lsb = 1.0 / 8388608.0;
  double worst = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    worst = std::max(worst, std::abs(static_cast<double>(back.interleaved[i]) - frames[i]));
  }
  EXPECT_LE(worst, lsb * 1.0001);
  EXPECT_GT(worst, 0.0);  // really quantised: the file is not float
  // 44-byte header + 3 bytes per sample: 24-bit PCM.
  EXPECT_EQ(fs::file_size(path), 44u + frames.size() * 3);
}

TEST(Wav, Pcm24ClipsInsteadOfWrapping) {
  ScratchDir dir;
  const std::string path = dir.Path("clip.wav");
  WriteWav(path, {48000, 1}, std::vector<float>{1.5f, -2.0f, 0.25f});
  const WavData back = ReadWav(path);
  ASSERT_EQ(back.interleaved.size(), 3u);
  EXPECT_GT(back.interleaved[0], 0.999f);
  EXPECT_LE(back.interleaved[0], 1.0f);
  EXPECT_LT(back.interleaved[1], -0.999f);
  EXPECT_FLOAT_EQ(back.interleaved[2], 0.25f);
}

TEST(Wav, SameInputGivesIdenticalBytesAndNoPeakChunk) {
  ScratchDir dir;
  const std::vector<float> frames = TestFrames();
  for (WavSampleFormat sample : {WavSampleFormat::kPcm24, WavSampleFormat::kFloat32}) {
    WriteWav(dir.Path("a.wav"), {48000, 2, sample}, frames);
    ::usleep(1100 * 1000);  // a timestamp in the file would now differ
    WriteWav(dir.Path("b.wav"), {48000, 2, sample}, frames);
    const auto a = test::ReadBytes(dir.Path("a.wav"));
    EXPECT_EQ(a, test::ReadBytes(dir.Path("b.wav")));
    // libsndfile adds a PEAK chunk (with a timestamp) to float files unless told not to.
    const std::string text(a.begin(), a.begin() + 200);
    EXPECT_EQ(text.find("PEAK"), std::string::npos);
  }
}

void ExpectRefusedWithNoFile(const std::string& path) {
  try {
    WriteWav(path, {48000, 1}, std::vector<float>(100, 0.1f));
    FAIL() << "writing " << path << " should fail";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  EXPECT_EQ(test::TempFilesBeside(path), 0);
}

TEST(Wav, MissingDirectoryIsAnErrorAndLeavesNoFile) {
  ScratchDir dir;
  const std::string path = dir.Path("no/such/dir/out.wav");
  ExpectRefusedWithNoFile(path);
  EXPECT_FALSE(fs::exists(path));
}

TEST(Wav, NonWritableDirectoryIsAnErrorAndLeavesNoFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
  ScratchDir dir;
  fs::create_directory(dir.Path("ro"));
  fs::permissions(dir.Path("ro"), fs::perms::owner_read | fs::perms::owner_exec);
  const std::string path = dir.Path("ro/out.wav");
  ExpectRefusedWithNoFile(path);
  EXPECT_FALSE(fs::exists(path));
}

TEST(Wav, FailedRenameRemovesTheTemporaryFile) {
  ScratchDir dir;
  // The target is a non-empty directory: the temporary file is written, the rename fails.
  const std::string path = dir.Path("taken.wav");
  fs::create_directories(path + "/inside");
  ExpectRefusedWithNoFile(path);
  EXPECT_TRUE(fs::is_directory(path));
}

TEST(Wav, StreamWriterMatchesWriteWavAndOnlyAppearsWhenFinalized) {
  ScratchDir dir;
  const std::vector<float> frames = TestFrames();
  WriteWav(dir.Path("whole.wav"), {48000, 2}, frames);

  const std::string path = dir.Path("stream.wav");
  WavStreamWriter writer;
  writer.Open(path, {48000, 2});
  for (std::size_t at = 0; at < frames.size(); at += 2 * 257) {
    const std::size_t n = std::min<std::size_t>(2 * 257, frames.size() - at);
    writer.Append(std::span<const float>(frames).subspan(at, n));
  }
  EXPECT_EQ(writer.framesWritten(), 3000u);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(test::TempFilesBeside(path), 1);
  writer.Finalize();
  EXPECT_EQ(test::TempFilesBeside(path), 0);
  EXPECT_EQ(test::ReadBytes(path), test::ReadBytes(dir.Path("whole.wav")));
}

TEST(Wav, UnfinishedStreamLeavesNothing) {
  ScratchDir dir;
  const std::string path = dir.Path("abandoned.wav");
  {
    WavStreamWriter writer;
    writer.Open(path, {48000, 2});
    writer.Append(TestFrames());
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(test::TempFilesBeside(path), 0);
}

TEST(Wav, PartialFrameIsRefused) {
  ScratchDir dir;
  WavStreamWriter writer;
  writer.Open(dir.Path("odd.wav"), {48000, 2});
  EXPECT_THROW(writer.Append(std::vector<float>{0.1f, 0.2f, 0.3f}), RenderError);
}

TEST(Wav, ReadingAMissingFileNamesIt) {
  ScratchDir dir;
  const std::string path = dir.Path("absent.wav");
  try {
    ReadWav(path);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Wav, MixToMonoAveragesChannels) {
  WavData data;
  data.channels = 2;
  data.sampleRate = 48000;
  data.interleaved = {1.0f, 0.0f, 0.5f, -0.5f, -1.0f, -0.5f};
  EXPECT_EQ(MixToMono(data), (std::vector<float>{0.5f, 0.0f, -0.75f}));
}

}  // namespace
}  // namespace msd::render
