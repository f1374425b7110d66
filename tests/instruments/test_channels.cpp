// [scene] channels up to kMaxChannels (64) in every kind of scene (issue 31): a control-rate
// model, an audio-rate one and a polyphonic one, each heard through mics on channel 12 of 16
// (0-based) and through the same mics in a mono scene. Channel 12 must be the mono render
// sample for sample and every other channel silent: the frame is `channels` wide all the way
// down (Microphones, Polyphony::Frame, the player's modes), with nothing folded or dropped.
// The voices of a wide scene play on its channels 1 and 2, as in a stereo one.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr int kWide = 16, kHeard = 12, kBlock = 256, kFrames = 20 * kBlock;

// kFrames of the scene, interleaved, with a note-on (60, velocity 110) at frame 10.
std::vector<float> Play(SceneDef def, int channels) {
  def.channels = channels;
  for (ListenDef& l : def.listens) l.channel = channels == 1 ? -1 : kHeard;
  def.gestures.clear();
  ScenePlayer p(std::make_shared<const Scene>(std::move(def)), kRate, kBlock);
  std::vector<float> out(static_cast<std::size_t>(kFrames) * channels);
  for (int at = 0; at < kFrames; at += kBlock) {
    std::vector<MidiMessage> midi;
    if (at == 0) midi.push_back({10, 0x90, 60, 110});
    p.Process(midi,
              std::span<float>(out.data() + static_cast<std::size_t>(at) * channels,
                               static_cast<std::size_t>(kBlock) * channels),
              kBlock);
  }
  return out;
}

void ExpectChannelIsTheMonoRender(const SceneDef& def) {
  ASSERT_FALSE(def.listens.empty());
  const std::vector<float> mono = Play(def, 1), wide = Play(def, kWide);
  double peak = 0;
  for (int f = 0; f < kFrames; ++f) {
    peak = std::max(peak, std::abs(static_cast<double>(mono[f])));
    ASSERT_EQ(wide[f * kWide + kHeard], mono[f]) << "frame " << f;
    for (int c = 0; c < kWide; ++c) {
      if (c == kHeard) continue;
      ASSERT_EQ(wide[f * kWide + c], 0.0f) << "frame " << f << " channel " << c;
    }
  }
  EXPECT_GT(peak, 1e-3) << "the note must sound, or the comparison proves nothing";
}

TEST(Channels, AudioRateSceneHearsItsMicsOnTheirChannel) {
  SceneDef d = LoadPresetDef("string");
  ASSERT_TRUE(d.clock.Audio());
  ExpectChannelIsTheMonoRender(d);
}

TEST(Channels, ControlRateSceneHearsItsMicsOnTheirChannel) {
  SceneDef d = LoadPresetDef("string");  // the same string, ticked at 4 kHz (kControl)
  d.clock.kind = Clock::Kind::kRate;
  d.clock.hz = 4000;
  ExpectChannelIsTheMonoRender(d);
}

TEST(Channels, PolyphonicSceneHearsEachCopyOnItsChannel) {
  SceneDef d = LoadPresetDef("keys");
  ASSERT_GT(d.polyphony, 0);
  ExpectChannelIsTheMonoRender(d);
}

// The voices are mono or stereo synthesisers: in a 16-channel scene they play on channels 1
// and 2 exactly as in a stereo one, and the 14 others stay silent (no mics here).
TEST(Channels, VoicesPlayOnTheFirstTwoChannelsOfAWideScene) {
  SceneDef d = LoadPresetDef("additive");
  ASSERT_FALSE(d.voices.empty());
  ASSERT_TRUE(d.listens.empty());
  const std::vector<float> stereo = Play(d, 2), wide = Play(d, kWide);
  double peak = 0;
  for (int f = 0; f < kFrames; ++f) {
    peak = std::max(peak, std::abs(static_cast<double>(stereo[2 * f])));
    ASSERT_EQ(wide[f * kWide], stereo[2 * f]) << "frame " << f;
    ASSERT_EQ(wide[f * kWide + 1], stereo[2 * f + 1]) << "frame " << f;
    for (int c = 2; c < kWide; ++c) ASSERT_EQ(wide[f * kWide + c], 0.0f) << "channel " << c;
  }
  EXPECT_GT(peak, 1e-3) << "the note must sound, or the comparison proves nothing";
}

TEST(Channels, TheLoaderTakesUpTo64AndRefusesMore) {
  const auto scene = [](int channels, int listenChannel) {
    return "[scene]\nchannels = " + std::to_string(channels) +
           "\n[model]\ndims = 1\n[[mass]]\nposition = [0]\n[[listen]]\nmass = 0\nchannel = " +
           std::to_string(listenChannel) + "\n";
  };
  EXPECT_EQ(LoadSceneText(scene(64, 63), "wide.toml").channels, kMaxChannels);
  EXPECT_EQ(kMaxChannels, 64);
  try {
    LoadSceneText(scene(65, 0), "wide.toml");
    FAIL() << "65 channels loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("wide.toml:2: scene.channels"), std::string::npos)
        << e.what();
  }
  try {
    LoadSceneText(scene(16, 16), "wide.toml");
    FAIL() << "a mic on channel 16 of 16 (0-based) loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("listen[0].channel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace msd::test
