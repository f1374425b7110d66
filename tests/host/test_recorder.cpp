#include "host/recorder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>
#include <vector>

#include "fileformats/wav_reader.h"

namespace msd::host {
namespace {

std::string TempWav(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(Recorder, WritesEverySampleInOrderAndFinalisesOnStop) {
  const std::string path = TempWav("recorder_all.wav");
  Recorder rec(path, 48000, 2, 0.5);
  std::vector<float> block(2 * 64);
  float v = 0;
  for (int b = 0; b < 2000; ++b) {  // 2.7 s through a 0.5 s ring: the writer must keep up
    for (auto& x : block) x = (v += 1e-6f);
    ASSERT_TRUE(rec.Push(block));
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  rec.Stop();
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(rec.Overruns(), 0u);
  const render::WavData wav = render::ReadWav(path);
  ASSERT_EQ(wav.frames(), 2000u * 64);
  ASSERT_EQ(wav.channels, 2);
  float want = 0;
  for (std::size_t i = 0; i < wav.interleaved.size(); ++i) {
    want += 1e-6f;
    ASSERT_EQ(wav.interleaved[i], want) << "sample " << i;
  }
  std::filesystem::remove(path);
}

TEST(Recorder, AFullRingCountsWholeBlocksAsOverrunsAndStaysAligned) {
  const std::string path = TempWav("recorder_overrun.wav");
  // 0.001 s at 48 kHz stereo = 96 samples -> a 128-sample ring: two 64-sample blocks fit.
  Recorder rec(path, 48000, 2, 0.001);
  std::vector<float> block(64, 0.25f);
  int pushed = 0, refused = 0;
  for (int i = 0; i < 1000; ++i) (rec.Push(block) ? pushed : refused)++;
  rec.Stop();
  EXPECT_EQ(rec.Overruns(), static_cast<std::uint64_t>(refused));
  const render::WavData wav = render::ReadWav(path);
  EXPECT_EQ(wav.frames(), static_cast<std::size_t>(pushed) * 32);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace msd::host
