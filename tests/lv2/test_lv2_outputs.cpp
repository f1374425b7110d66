// https://msdsynth.org/lv2/instrument-16 (issue 31): 16 audio outputs, out_1 .. out_16, in
// lilv. Playing tests/cli/data/sixteen.toml (an oscillator a channel), out_k equals channel k
// of `msdsynth render --float` to float precision, with nothing allocated or locked in run();
// the stereo instrument plays that scene's first two channels on out_l and out_r.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "fileformats/wav_reader.h"
#include "tests/host/rt_interpose.h"
#include "tests/lv2/lilv_test_host.h"

namespace msd::lv2test {
namespace {

constexpr double kOutputsRate = 48000;
constexpr double kOutputsSeconds = 1;
constexpr float kOutputsTolerance = 1e-6f;  // as test_lv2_render.cpp: float precision
const std::string kScene = std::string(MSD_SOURCE_DIR) + "/tests/cli/data/sixteen.toml";

render::WavData RenderSixteen() {
  const auto wav = std::filesystem::temp_directory_path() / "msd_lv2_sixteen.wav";
  const std::string cmd = std::string(MSDSYNTH) + " render " + kScene +
                          " --float --quiet --seconds 1 -o " + wav.string() + " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
  return render::ReadWav(wav.string());
}

// The largest |out - channel c of ref|, and channel c's peak.
std::pair<float, float> Difference(const render::WavData& ref, int c,
                                   const std::vector<float>& out) {
  EXPECT_EQ(out.size(), ref.frames());
  float worst = 0, peak = 0;
  for (std::size_t f = 0; f < std::min(out.size(), ref.frames()); ++f) {
    const float r = ref.interleaved[f * ref.channels + c];
    worst = std::max(worst, std::fabs(r - out[f]));
    peak = std::max(peak, std::fabs(r));
  }
  return {worst, peak};
}

// An instance with sixteen.toml loaded through patch:Set (the worker) and swapped in.
void LoadSixteen(TestInstance& plugin) {
  plugin.Activate();
  plugin.QueuePatchSet(std::string(kNs) + "scene", kScene, true);
  plugin.Run(64, nullptr, nullptr);  // the job goes to the worker
  plugin.Settle();                   // its response swaps the scene in, before the next run
}

TEST(Lv2Outputs, Instrument16PlaysChannelKOnOutK) {
  const render::WavData ref = RenderSixteen();
  ASSERT_EQ(ref.channels, 16);
  PluginWorld world(MSD_LV2_BUNDLE_DIR, kPlugin16);
  ASSERT_EQ(lilv_plugin_get_num_ports(world.Plugin()), 28u);
  TestInstance plugin(world, kOutputsRate, 512);
  LoadSixteen(plugin);
  const std::size_t skip = plugin.Outputs().at(0).size();  // what played before the swap
  plugin.SetHooks({msd_rt_probe.enter, msd_rt_probe.leave});
  const RtProbeCounts before = msd_rt_probe_counts();
  std::vector<float> left, right;
  plugin.Render(kOutputsSeconds, 256, {}, left, right);
  const RtProbeCounts after = msd_rt_probe_counts();
  EXPECT_GT(after.callbacks - before.callbacks, 0u);
  EXPECT_EQ(after.allocations - before.allocations, 0u) << "allocations in run()";
  EXPECT_EQ(after.mutexLocks - before.mutexLocks, 0u) << "locks in run()";
  ASSERT_EQ(plugin.Outputs().size(), 16u);
  for (int k = 0; k < 16; ++k) {
    const std::vector<float>& all = plugin.Outputs()[k];
    const std::vector<float> out(all.begin() + static_cast<std::ptrdiff_t>(skip), all.end());
    const auto [worst, peak] = Difference(ref, k, out);
    EXPECT_GT(peak, 0.2f) << "out_" << k + 1 << ": the render's channel is silent";
    EXPECT_LE(worst, kOutputsTolerance) << "out_" << k + 1;
  }
}

TEST(Lv2Outputs, StereoInstrumentPlaysAWideScenesFirstTwoChannels) {
  const render::WavData ref = RenderSixteen();
  PluginWorld world(MSD_LV2_BUNDLE_DIR);
  TestInstance plugin(world, kOutputsRate, 512);
  LoadSixteen(plugin);
  std::vector<float> left, right;
  plugin.Render(kOutputsSeconds, 256, {}, left, right);
  EXPECT_LE(Difference(ref, 0, left).first, kOutputsTolerance);
  EXPECT_LE(Difference(ref, 1, right).first, kOutputsTolerance);
  EXPECT_GT(Difference(ref, 1, left).first, 0.1f) << "out_l is channel 1, not channel 2";
}

}  // namespace
}  // namespace msd::lv2test
