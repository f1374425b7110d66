// The callback offline: MIDI at its sample offset, the --seconds frame limit, and the
// crossfaded preset hand-over, with a real ScenePlayer on a small test scene.
#include "host/audio_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "fileformats/wav_reader.h"

namespace msd::host {
namespace {

constexpr double kRate = 48000;

std::unique_ptr<ScenePlayer> SinePlayer() {
  return std::make_unique<ScenePlayer>(LoadScene(std::string(MSD_HOST_TEST_DATA) + "/sine.toml"),
                                       kRate, 512);
}

EngineConfig Config() {
  EngineConfig c;
  c.sampleRate = kRate;
  c.maxBlockFrames = 512;
  c.crossfadeFrames = 480;
  return c;
}

std::int64_t NsForFrames(double frames) {
  return static_cast<std::int64_t>(frames * 1e9 / kRate);
}

TEST(AudioEngine, FrameOffsetPlacesEventsOneBlockLateAtTheirArrivalOffset) {
  const std::int64_t t = 1'000'000'000;
  EXPECT_EQ(AudioEngine::FrameOffset(t - NsForFrames(64), t, 64, kRate), 0);
  EXPECT_EQ(AudioEngine::FrameOffset(t - NsForFrames(32), t, 64, kRate), 32);
  EXPECT_EQ(AudioEngine::FrameOffset(t - NsForFrames(1.5), t, 64, kRate), 62);
  EXPECT_EQ(AudioEngine::FrameOffset(t - NsForFrames(1000), t, 64, kRate), 0);  // late: first
  EXPECT_EQ(AudioEngine::FrameOffset(t + 5000, t, 64, kRate), 63);              // clock skew: last
}

TEST(AudioEngine, ANoteSoundsFromItsSampleOffsetInTheBlock) {
  AudioEngine engine(Config(), SinePlayer());
  auto& q = engine.AddMidiSource();
  std::vector<float> out(256 * 2);
  const std::int64_t t0 = 5'000'000'000;
  engine.Process(out.data(), 256, t0, false);
  for (float x : out) ASSERT_EQ(x, 0.0f);  // silent before any note
  const std::int64_t t1 = t0 + NsForFrames(256);
  // Arrived 56 frames before this callback: offset 200 of this block.
  ASSERT_TRUE(q.TryPush({t1 - NsForFrames(56), 0x90, 69, 127}));
  engine.Process(out.data(), 256, t1, false);
  for (int f = 0; f < 200; ++f) ASSERT_EQ(out[2 * f], 0.0f) << "frame " << f;
  float peak = 0;
  for (int f = 200; f < 256; ++f) peak = std::max(peak, std::abs(out[2 * f]));
  EXPECT_GT(peak, 0.0f);
  EXPECT_EQ(engine.ReadStatus().midiReceived, 1u);
}

TEST(AudioEngine, FrameLimitStopsRecordingExactlyAndReportsFinished) {
  const std::string path = (std::filesystem::temp_directory_path() / "engine_limit.wav").string();
  AudioEngine engine(Config(), SinePlayer());
  Recorder rec(path, static_cast<int>(kRate), 2);
  engine.AttachRecorder(&rec);
  engine.SetFrameLimit(1000);
  std::vector<float> out(256 * 2);
  std::int64_t t = 0;
  for (int i = 0; i < 3; ++i) engine.Process(out.data(), 256, t += NsForFrames(256), false);
  EXPECT_FALSE(engine.Finished());
  engine.Process(out.data(), 256, t += NsForFrames(256), true);
  EXPECT_TRUE(engine.Finished());
  engine.Process(out.data(), 256, t += NsForFrames(256), false);
  rec.Stop();
  const EngineStatus s = engine.ReadStatus();
  EXPECT_EQ(s.frames, 1000u);
  EXPECT_EQ(s.framesRecorded, 1000u);
  EXPECT_EQ(s.xruns, 1u);
  EXPECT_EQ(render::ReadWav(path).frames(), 1000u);
  std::filesystem::remove(path);
}

TEST(AudioEngine, PresetSwitchCrossfadesWithoutAStepAndFreesTheOldSceneOffTheAudioThread) {
  AudioEngine engine(Config(), SinePlayer());
  auto& q = engine.AddMidiSource();
  std::vector<float> out(64 * 2);
  std::vector<float> left;
  std::int64_t t = 0;
  ASSERT_TRUE(q.TryPush({0, 0x90, 69, 127}));
  for (int i = 0; i < 100; ++i) {  // the note sounds
    engine.Process(out.data(), 64, t += NsForFrames(64), false);
    for (int f = 0; f < 64; ++f) left.push_back(out[2 * f]);
  }
  auto next = SinePlayer();  // silent: no note held
  ASSERT_TRUE(engine.PostPlayer(next));
  EXPECT_EQ(next, nullptr);
  const std::size_t switchAt = left.size();
  for (int i = 0; i < 20; ++i) {
    engine.Process(out.data(), 64, t += NsForFrames(64), false);
    for (int f = 0; f < 64; ++f) left.push_back(out[2 * f]);
  }
  float peak = 0, step = 0;
  for (std::size_t i = switchAt - 2000; i < switchAt; ++i) peak = std::max(peak, std::abs(left[i]));
  for (std::size_t i = switchAt - 100; i < switchAt + 600; ++i)
    step = std::max(step, std::abs(left[i] - left[i - 1]));
  ASSERT_GT(peak, 0.01f);
  // A 440 Hz sine moves at most 2*pi*440/48000 = 5.8 % of its peak per sample.
  EXPECT_LT(step, 0.07f * peak);
  for (std::size_t i = switchAt + 480; i < left.size(); ++i) ASSERT_EQ(left[i], 0.0f);
  EXPECT_EQ(engine.ReadStatus().presetSwitches, 1u);
  EXPECT_EQ(engine.CollectRetired(), 1);
}

// A scene wider than the device (issue 31): 16 channels on 2 outputs at the engine's largest
// block. Outputs 1 and 2 are the scene's channels 1 and 2, as the player renders them alone;
// the scratch buffer holds all 16 channels of the block (it held 2 before: a block of a wide
// scene ran past its end, which ASan sees in scripts/sanitize.sh), and 4 outputs for a 2-output
// scene still repeat its last channel.
namespace wide {
const std::string kSixteen = std::string(MSD_HOST_TEST_DATA) + "/../../cli/data/sixteen.toml";
}

TEST(AudioEngine, AWideSceneOnTwoOutputsPlaysItsFirstTwoChannels) {
  AudioEngine engine(Config(),
                     std::make_unique<ScenePlayer>(LoadScene(wide::kSixteen), kRate, 512));
  ScenePlayer alone(LoadScene(wide::kSixteen), kRate, 512);
  std::vector<float> out(512 * 2), ref(512 * 16);
  for (int block = 0; block < 4; ++block) {
    engine.Process(out.data(), 512, 0, false);
    alone.Process({}, ref, 512);
    for (int f = 0; f < 512; ++f) {
      ASSERT_EQ(out[2 * f], ref[16 * f]) << "frame " << f;
      ASSERT_EQ(out[2 * f + 1], ref[16 * f + 1]) << "frame " << f;
    }
  }
  EXPECT_NE(out[2 * 511], out[2 * 511 + 1]) << "two oscillators of their own, not one copied";
}

TEST(AudioEngine, AStereoSceneOnFourOutputsRepeatsItsLastChannel) {
  EngineConfig c = Config();
  c.outputChannels = 4;
  AudioEngine engine(c, SinePlayer());
  auto& q = engine.AddMidiSource();
  ASSERT_TRUE(q.TryPush({0, 0x90, 69, 127}));
  std::vector<float> out(256 * 4);
  engine.Process(out.data(), 256, NsForFrames(256), false);
  float peak = 0;
  for (int f = 0; f < 256; ++f) {
    peak = std::max(peak, std::abs(out[4 * f]));
    for (int k = 2; k < 4; ++k) ASSERT_EQ(out[4 * f + k], out[4 * f + 1]) << "frame " << f;
  }
  EXPECT_GT(peak, 0.0f);
}

}  // namespace
}  // namespace msd::host
