// tick_rate = "audio" in the player: a tick per sample at the rate it runs at, Hz converted
// for that rate, stability warned by name at 22,050 and 192,000 Hz, [[listen]] mics, strike
// and pluck exciters, and block-size invariance of the audio-rate presets.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/tuning.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

std::shared_ptr<const Scene> SceneOf(const std::string& text) {
  return std::make_shared<Scene>(LoadSceneText(text, "audio.toml"));
}

// A chain whose links are tuned in Hz: each mobile mass has two of them, so sum(K)/M =
// 4 (1 - cos(2π 6000 / rate)) passes 4 once 6000 Hz is above a quarter of the rate.
const char* const kHzChain = R"(
[model]
dims = 1
tick_rate = "audio"
[[generate]]
type = "chain"
name = "c"
count = 5
fixed_ends = true
link = { name = "fast", frequency_hz = 6000 }
[[listen]]
mass = 2
)";

TEST(AudioRate, TicksOncePerSampleAtTheHostsRate) {
  for (double rate : {22050.0, 48000.0, 96000.0}) {
    ScenePlayer p(SceneOf(kHzChain), rate, 64);
    EXPECT_EQ(p.TickRate(), rate);
    std::vector<float> out(1000);
    p.Process({}, out, 1000);
    EXPECT_EQ(p.Counters().ticks, 1000u);
  }
}

TEST(AudioRate, HzConvertedForTheActualRate) {
  for (double rate : {44100.0, 96000.0}) {
    auto at = SceneAtRate(SceneOf(kHzChain), rate);
    EXPECT_EQ(at->Def().clock.hz, rate);
    ASSERT_FALSE(at->Def().links.empty());
    EXPECT_DOUBLE_EQ(at->Def().links[0].stiffness, tuning::StiffnessForFrequency(6000, 1, rate));
  }
}

TEST(AudioRate, UnstableAt22050WarnsByNameStableAt192000) {
  ScenePlayer low(SceneOf(kHzChain), 22050, 64);
  ASSERT_FALSE(low.Warnings().empty());
  EXPECT_NE(low.Warnings()[0].find("'fast'"), std::string::npos) << low.Warnings()[0];
  EXPECT_NE(low.Warnings()[0].find("'c'"), std::string::npos) << low.Warnings()[0];
  ScenePlayer high(SceneOf(kHzChain), 192000, 64);
  EXPECT_TRUE(high.Warnings().empty()) << high.Warnings()[0];
}

std::string StrikeScene(double hammerMass) {
  return std::string(R"(
[model]
dims = 1
tick_rate = "audio"
[[mass]]
name = "wall"
mobile = false
position = [0]
[[mass]]
name = "target"
position = [1]
[[link]]
name = "spring"
mass1 = "wall"
mass2 = "target"
frequency_hz = 200
[[note]]
type = "strike"
mass = "target"
stiffness = 0.1
speed = 480
hammer_mass = )") +
         std::to_string(hammerMass) + "\n[[listen]]\nmass = \"target\"\n";
}

TEST(AudioRate, StiffHammerWarnedByNameAtBothRates) {
  // K/M = 0.1 / 0.01 = 10 >= 4: unstable at any rate (the contact is in model units).
  for (double rate : {22050.0, 192000.0}) {
    ScenePlayer p(SceneOf(StrikeScene(0.01)), rate, 64);
    ASSERT_EQ(p.Warnings().size(), 1u) << rate;
    EXPECT_NE(p.Warnings()[0].find("'hammer'"), std::string::npos) << p.Warnings()[0];
    EXPECT_NE(p.Warnings()[0].find("'hammer_contact'"), std::string::npos) << p.Warnings()[0];
  }
  ScenePlayer fine(SceneOf(StrikeScene(1.0)), 48000, 64);
  EXPECT_TRUE(fine.Warnings().empty());
}

TEST(AudioRate, StrikePushesAndNeverPulls) {
  ScenePlayer p(SceneOf(StrikeScene(1.0)), 48000, 64);
  const int hammer = 2;  // after the wall and the target
  const MidiMessage note{0, 0x90, 60, 127};
  std::vector<float> out(1);
  double hammerForceMax = -1e9, hammerForceMin = 1e9, targetMax = 0;
  for (int i = 0; i < 4000; ++i) {
    p.Process(i == 0 ? std::span<const MidiMessage>(&note, 1) : std::span<const MidiMessage>(), out,
              1);
    hammerForceMax = std::max(hammerForceMax, p.MassValue(hammer, 0, 2));
    hammerForceMin = std::min(hammerForceMin, p.MassValue(hammer, 0, 2));
    targetMax = std::max(targetMax, p.MassValue(1, 0, 0) - 1.0);
  }
  EXPECT_LE(hammerForceMax, 0.0);             // the contact only pushes the hammer back, on -x
  EXPECT_LT(hammerForceMin, -1e-4);           // and it did push
  EXPECT_GT(targetMax, 1e-3);                 // the target went +x
  EXPECT_LT(p.MassValue(hammer, 0, 1), 0.0);  // the hammer flew back
}

TEST(AudioRate, PluckDisplacesByVelocityAndLetsGo) {
  const std::string scene = std::string(kHzChain) +
                            "[[note]]\ntype = \"pluck\"\nmass = 2\n"
                            "amount = 0.254\n";
  ScenePlayer p(SceneOf(scene), 192000, 64);  // stable here
  const MidiMessage note{0, 0x90, 60, 64};
  std::vector<float> out(1);
  p.Process(std::span<const MidiMessage>(&note, 1), out, 1);
  // After the pluck and one tick: the mic hears about 0.254 * 64/127 = 0.128, less one
  // tick's pull back (2 K 0.128 with K = 0.038), times the default [scene] gain of 0.5.
  EXPECT_NEAR(p.MassValue(2, 0, 0) - 2.0, 0.128 * (1 - 2 * 0.0384), 1e-4);
  EXPECT_FLOAT_EQ(out[0], static_cast<float>(0.5 * (p.MassValue(2, 0, 0) - 2.0)));
  std::vector<float> more(200);
  p.Process({}, more, 200);
  float lo = 1;
  for (float v : more) lo = std::min(lo, v);
  EXPECT_LT(lo, 0.0f);  // released: it swings through rest
}

TEST(AudioRate, MicAtRestIsSilentAndTakesGainAndChannel) {
  const std::string scene = std::string(R"(
[scene]
channels = 2
gain = 1
)") + kHzChain + "channel = 1\ngain = 2\n[[note]]\ntype = \"pluck\"\nmass = 2\namount = 0.1\n";
  ScenePlayer p(SceneOf(scene), 192000, 64);
  std::vector<float> out(2 * 100);
  p.Process({}, out, 100);
  for (float v : out) EXPECT_EQ(v, 0.0f);  // position is the displacement from load
  const MidiMessage note{0, 0x90, 60, 127};
  p.Process(std::span<const MidiMessage>(&note, 1), out, 100);
  EXPECT_EQ(out[0], 0.0f);  // channel 0 hears nothing
  EXPECT_FLOAT_EQ(out[199], static_cast<float>(2 * (p.MassValue(2, 0, 0) - 2.0)));
  EXPECT_NEAR(out[1], 2 * 0.1, 0.02);
}

// Bad input: one line naming the file, line and field.
TEST(AudioRate, BadFieldsAreOneLineNamingTheField) {
  const std::string head = "[model]\ndims = 1\ntick_rate = \"audio\"\n[[mass]]\nposition = [0]\n";
  const std::pair<std::string, std::string> cases[] = {
      {"[model]\ntick_rate = \"audioo\"\n", "audio.toml:2: model.tick_rate: 'audioo' is not"},
      {head + "[[listen]]\nmass = 0\nwhat = \"speeed\"\n", "audio.toml:8: listen[0].what:"},
      {head + "[[listen]]\nmass = 5\n", "audio.toml:7: listen[0].mass: no mass"},
      {head + "[[listen]]\nmass = 0\nchannel = 1\n", "audio.toml:8: listen[0].channel:"},
      {head + "[[note]]\ntype = \"strike\"\nmass = 0\namount = 1\n",
       "audio.toml:9: note[0].amount: belongs to type = \"pluck\""},
      {head + "[[note]]\ntype = \"hit\"\nmass = 0\n", "audio.toml:7: note[0].type:"},
  };
  for (const auto& [text, want] : cases) {
    try {
      LoadSceneText(text, "audio.toml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ScriptError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(want, 0), 0u) << e.what();
    }
  }
}

// The audio-rate presets, with notes on odd frames: bit-exact over block sizes.
TEST(AudioRate, PresetsAreBlockSizeInvariant) {
  for (const char* preset : {"string", "membrane"}) {
    const SceneDef def = LoadPresetDef(preset);
    std::vector<render::TimedMidiEvent> midi;
    for (int i = 0; i < 6; ++i) {
      midi.push_back(render::TimedMidiEvent{0.0137 + 0.071 * i, 0x90, 60,
                                            static_cast<std::uint8_t>(40 + 15 * i)});
    }
    std::vector<float> ref;
    for (int block : {256, 1, 63, 64}) {
      RenderSpec spec;
      spec.seconds = 0.5;
      spec.blockFrames = block;
      spec.midi = midi;
      const std::vector<float> out = RenderMono(def, spec);
      if (ref.empty()) {
        ref = out;
        float peak = 0;
        for (float v : ref) peak = std::max(peak, std::abs(v));
        EXPECT_GT(peak, 1e-3f) << preset;
      } else {
        ASSERT_EQ(out.size(), ref.size());
        for (size_t i = 0; i < ref.size(); ++i)
          ASSERT_EQ(out[i], ref[i]) << preset << " block " << block << " sample " << i;
      }
    }
  }
}

}  // namespace
}  // namespace msd::test
