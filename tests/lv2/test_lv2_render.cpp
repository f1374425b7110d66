// The plugin against `msdsynth render`: per bundled preset, loaded through the preset's state
// (lilv, the worker), every preset the bundle ships, driven with the preset's demo MIDI file
// where it has one, else a few notes (the plugin plays no gestures), the output equals
// `msdsynth render PRESET [--midi NOTES.mid] --float` to float precision at block sizes 1, 64
// and 512, and run() allocates and locks nothing (the interposer of tests/host/rt_interpose.cpp
// counts around run() and the worker's responses); every sample is finite and the sound is not
// silence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "fileformats/midi_file.h"
#include "fileformats/wav_reader.h"
#include "instruments/scene/scene.h"
#include "tests/host/rt_interpose.h"
#include "tests/lv2/lilv_test_host.h"

namespace msd::lv2test {
namespace {

constexpr double kRate = 48000;
constexpr double kSeconds = 4;
// The audio-rate meshes cost more a second: 2 s hold their first two notes.
double SecondsOf(const std::string& preset) {
  return preset == "bell" || preset == "delaunay" || preset == "membrane" ? 2.0 : kSeconds;
}
// Float precision: the same computation gives the same samples; allow one float ulp of the
// signal's scale for a compiler's contraction differing between the two binaries.
constexpr float kTolerance = 1e-6f;

std::string Bundle() {
  return MSD_LV2_BUNDLE_DIR;
}

std::filesystem::path ScratchDir() {
  const auto dir = std::filesystem::temp_directory_path() / "msd_lv2_render";
  std::filesystem::create_directories(dir);
  return dir;
}

// The plugin plays no gestures (silent until played): a preset without a demo MIDI file is
// played these notes, written to a standard MIDI file for `render --midi` (960 ticks a second:
// 480 a quarter at the default 120 bpm).
const std::vector<render::TimedMidiEvent> kNotes = {
    {0.05, 0x90, 60, 110}, {0.5, 0x90, 67, 100}, {1.0, 0x80, 60, 0}, {1.5, 0x80, 67, 0}};

std::string WriteNotesMidi() {
  std::string track;
  long last = 0;
  for (const auto& e : kNotes) {
    const long at = std::lround(e.seconds * 960), delta = at - last;
    last = at;
    if (delta >= 128) track += static_cast<char>(0x80 | (delta >> 7));
    track += static_cast<char>(delta & 0x7F);
    track += {static_cast<char>(e.status), static_cast<char>(e.data1), static_cast<char>(e.data2)};
  }
  track += std::string("\x00\xFF\x2F\x00", 4);
  std::string file("MThd\0\0\0\x06\0\0\0\x01\x01\xE0MTrk", 18);
  for (int shift : {24, 16, 8, 0}) file += static_cast<char>((track.size() >> shift) & 0xFF);
  file += track;
  const std::string path = (ScratchDir() / "notes.mid").string();
  std::ofstream(path, std::ios::binary) << file;
  return path;
}

bool HasDemoMidi(const std::string& preset) {
  return !LoadSceneFile(Bundle() + "/scenes/" + preset + "/" + preset + ".toml").demoMidi.empty();
}

render::WavData RenderWithMsdsynth(const std::string& preset, double seconds = kSeconds) {
  const std::string wav = (ScratchDir() / (preset + ".wav")).string();
  const std::string midi = HasDemoMidi(preset) ? "" : " --midi " + WriteNotesMidi();
  const std::string cmd = std::string(MSDSYNTH) + " render " + preset + midi +
                          " --float --quiet --seconds " + std::to_string(seconds) + " -o " + wav +
                          " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
  return render::ReadWav(wav);
}

std::vector<render::TimedMidiEvent> DemoMidi(const std::string& preset) {
  const SceneDef def = LoadSceneFile(Bundle() + "/scenes/" + preset + "/" + preset + ".toml");
  if (def.demoMidi.empty()) return kNotes;
  return render::ReadMidiFile(def.demoMidi);
}

struct Difference {
  float worst = 0, peak = 0;
};

Difference Compare(const render::WavData& ref, const std::vector<float>& out, int channel) {
  Difference d;
  const std::size_t frames = ref.frames();
  EXPECT_EQ(out.size(), frames);
  for (std::size_t f = 0; f < std::min(frames, out.size()); ++f) {
    const float r = ref.interleaved[f * ref.channels + std::min(channel, ref.channels - 1)];
    d.worst = std::max(d.worst, std::fabs(r - out[f]));
    d.peak = std::max(d.peak, std::fabs(r));
  }
  return d;
}

class Lv2Render : public ::testing::TestWithParam<std::string> {};

TEST_P(Lv2Render, EqualsMsdsynthRenderAtEveryBlockSizeWithoutAllocating) {
  const std::string preset = GetParam();
  const double seconds = SecondsOf(preset);
  const render::WavData ref = RenderWithMsdsynth(preset, seconds);
  ASSERT_EQ(ref.sampleRate, static_cast<int>(kRate));
  const auto midi = DemoMidi(preset);
  PluginWorld world(Bundle());
  for (int block : {1, 64, 512}) {
    SCOPED_TRACE("block " + std::to_string(block));
    TestInstance plugin(world, kRate, 512);
    plugin.Activate();
    plugin.RestorePreset(std::string(kNs) + "preset-" + preset);
    plugin.Settle();  // the preset's scene is loaded and swapped in
    plugin.SetHooks({msd_rt_probe.enter, msd_rt_probe.leave});
    const RtProbeCounts before = msd_rt_probe_counts();
    std::vector<float> left, right;
    plugin.Render(seconds, block, midi, left, right);
    const RtProbeCounts after = msd_rt_probe_counts();
    EXPECT_GT(after.callbacks - before.callbacks, 0u);
    EXPECT_EQ(after.allocations - before.allocations, 0u) << "allocations in run()";
    EXPECT_EQ(after.frees - before.frees, 0u) << "frees in run()";
    EXPECT_EQ(after.mutexLocks - before.mutexLocks, 0u) << "locks in run()";
    // The plugin told the host (notify, patch:Set #scene) which scene it now plays.
    EXPECT_NE(plugin.NotifyText().find("/scenes/" + preset + "/"), std::string::npos);
    std::size_t notFinite = 0;
    for (const auto* ch : {&left, &right})
      for (float v : *ch) notFinite += !std::isfinite(v);
    EXPECT_EQ(notFinite, 0u) << "samples that are not finite";
    const Difference l = Compare(ref, left, 0), r = Compare(ref, right, 1);
    EXPECT_GT(l.peak, 1e-3f) << "the render is silent: nothing to compare";
    EXPECT_LE(l.worst, kTolerance * std::max(1.0f, l.peak)) << "left";
    EXPECT_LE(r.worst, kTolerance * std::max(1.0f, r.peak)) << "right";
    std::printf("%s block %d: worst |plugin - render| %.3g (peak %.3g)\n", preset.c_str(), block,
                std::max(l.worst, r.worst), l.peak);
  }
}

// Every preset the bundle ships (BundleShipsEveryPreset checks that this is presets/).
INSTANTIATE_TEST_SUITE_P(Presets, Lv2Render,
                         ::testing::Values("additive", "bell", "bowed", "delaunay", "flock",
                                           "granular", "keys", "membrane", "scale13", "sine",
                                           "string"));

// The bundle ships every preset of presets/ (each directory but examples/): its scene in
// scenes/NAME/NAME.toml and a preset that lilv lists, #preset-NAME; and no other.
TEST(Lv2Render, BundleShipsEveryPreset) {
  std::set<std::string> want, listed, bundled;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(MSD_SOURCE_DIR) + "/presets"))
    if (e.is_directory() && e.path().filename() != "examples") want.insert(e.path().filename());
  PluginWorld world(Bundle());
  const std::string prefix = std::string(kNs) + "preset-";
  for (const std::string& uri : world.Presets()) {
    ASSERT_EQ(uri.rfind(prefix, 0), 0u) << uri;
    listed.insert(uri.substr(prefix.size()));
  }
  for (const auto& e : std::filesystem::directory_iterator(Bundle() + "/scenes"))
    if (std::filesystem::exists(e.path() / (e.path().filename().string() + ".toml")))
      bundled.insert(e.path().filename());
  EXPECT_GE(want.size(), 10u);
  EXPECT_EQ(listed, want);
  EXPECT_EQ(bundled, want);
}

// Silent until played (issue 30): a preset whose scene has gestures (string plucks itself at
// 0.05 s in `render`) gives nothing when the host sends no notes, after a preset change too.
TEST(Lv2Render, SilentUntilPlayedAfterAPresetChange) {
  PluginWorld world(Bundle());
  TestInstance plugin(world, kRate, 512);
  plugin.Activate();
  for (const char* preset : {"string", "membrane"}) {
    plugin.RestorePreset(std::string(kNs) + "preset-" + preset);
    plugin.Settle();
    std::vector<float> left, right;
    plugin.Render(0.5, 256, {}, left, right);
    float peak = 0;
    for (float v : left) peak = std::max(peak, std::fabs(v));
    EXPECT_EQ(peak, 0.0f) << preset;
  }
}

// The comparison sees a change: the same run at -6 dB on the plugin's gain port differs
// from the render by far more than the tolerance, and by the gain.
TEST(Lv2Render, GainPortChangesTheSoundByItsFactor) {
  const render::WavData ref = RenderWithMsdsynth("sine");
  PluginWorld world(Bundle());
  TestInstance plugin(world, kRate, 512);
  plugin.Activate();
  plugin.RestorePreset(std::string(kNs) + "preset-sine");
  plugin.Settle();
  plugin.SetControl("gain", -6.0f);
  std::vector<float> left, right;
  plugin.Render(kSeconds, 64, DemoMidi("sine"), left, right);
  const Difference d = Compare(ref, left, 0);
  EXPECT_GT(d.worst, 100 * kTolerance * std::max(1.0f, d.peak));
  // After the first block's ramp, every sample is the render's times 10^(-6/20).
  const float g = std::pow(10.0f, -6.0f / 20.0f);
  float worst = 0;
  for (std::size_t f = 64; f < left.size(); ++f)
    worst = std::max(worst, std::fabs(left[f] - g * ref.interleaved[f * ref.channels]));
  EXPECT_LE(worst, 1e-6f);
}

}  // namespace
}  // namespace msd::lv2test
