// tick_rate = "audio" through the command line: the 100-mass string against Faust mi.lib's
// output for the same string (tests/cli/data/faust-string100-m2.txt, written by
// scripts/make_faust_reference.sh), in double through `simulate --rate` and in the float WAV
// of `render --float` through a [[listen]] mic; `--rate` refused for other scenes.
#include <gtest/gtest.h>

#include <fstream>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "tests/cli/cli_util.h"

namespace msd::cli::test {
namespace {

std::vector<double> FaustReference() {
  std::vector<double> ref;
  std::istringstream in(ReadFile(std::string(MSD_CLI_DATA) + "/faust-string100-m2.txt"));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') ref.push_back(std::stod(line));
  return ref;
}

// The samples of a mono 32-bit float WAV (render --float).
std::vector<float> ReadFloatWav(const std::string& path) {
  const std::string d = ReadFile(path);
  auto u32 = [&](size_t at) {
    std::uint32_t v;
    std::memcpy(&v, d.data() + at, 4);
    return v;
  };
  for (size_t i = 12; i + 8 <= d.size(); i += 8 + u32(i + 4)) {
    if (d.compare(i, 4, "data") != 0) continue;
    std::vector<float> x(u32(i + 4) / 4);
    std::memcpy(x.data(), d.data() + i + 8, x.size() * 4);
    return x;
  }
  return {};
}

double Peak(const std::vector<double>& v) {
  double p = 0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

// Faust's sample n is the string after n + 1 ticks: the tick that falls on sample n comes
// before the mic hears it, as in the player. simulate's row t is the state after t ticks.
TEST(AudioRate, SimulateEqualsFaustMiLibInDouble) {
  ScratchDir dir;
  const std::vector<double> ref = FaustReference();
  ASSERT_EQ(ref.size(), 4800u);
  const Result r = RunMsdsynth(dir, "simulate " + std::string(MSD_CLI_DATA) +
                                        "/faust-string100.toml --rate 48000 --ticks 4800 -o " +
                                        dir.Path("s.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv csv = ParseCsv(ReadFile(dir.Path("s.csv")));
  std::vector<double> m2;
  for (const auto& row : csv.rows)
    if (row[2] == "m2") m2.push_back(std::stod(row[3]) - 3);
  ASSERT_EQ(m2.size(), ref.size() + 1);
  const double peak = Peak(ref);
  ASSERT_GT(peak, 1e-3);  // the push reached m2
  double worst = 0;
  for (size_t n = 0; n < ref.size(); ++n) worst = std::max(worst, std::abs(m2[n + 1] - ref[n]));
  EXPECT_LT(worst, 1e-9 * peak);
  // One tick off is far off: the comparison sees the alignment.
  double shifted = 0;
  for (size_t n = 0; n < ref.size(); ++n) shifted = std::max(shifted, std::abs(m2[n] - ref[n]));
  EXPECT_GT(shifted, 1e-3 * peak);
}

TEST(AudioRate, FloatWavOfTheMicEqualsFaustToFloatPrecision) {
  ScratchDir dir;
  const std::vector<double> ref = FaustReference();
  const Result r = RunMsdsynth(dir, "render " + std::string(MSD_CLI_DATA) +
                                        "/faust-string100.toml --rate 48000 --seconds 0.1 "
                                        "--float -o " +
                                        dir.Path("s.wav"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<float> wav = ReadFloatWav(dir.Path("s.wav"));
  ASSERT_EQ(wav.size(), ref.size());
  const double peak = Peak(ref);
  double worst = 0;
  int beyondUlp = 0;
  for (size_t n = 0; n < ref.size(); ++n) {
    const double err = std::abs(double(wav[n]) - ref[n]);
    worst = std::max(worst, err);
    // A float neighbour of the reference: within one ulp of it (our double differs from
    // Faust's by ~1e-15, so a value near a rounding midpoint may round the other way).
    beyondUlp += err > std::ldexp(std::abs(ref[n]), -23) + 1e-9 * peak;
  }
  EXPECT_LE(worst, std::ldexp(peak, -24));  // half a float ulp of the peak
  EXPECT_EQ(beyondUlp, 0);
}

TEST(AudioRate, RateRefusedForAControlRateScene) {
  ScratchDir dir;
  const Result r = RunMsdsynth(
      dir, "simulate " + std::string(MSD_CLI_DATA) + "/faust-string60.msd --rate 48000 --ticks 10");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--rate"), std::string::npos) << r.err;
}

// Live play of a polyphonic preset: a note above the playable range is counted on the audio
// thread and warned about once by the control thread (as render does); none for notes in it.
Result PlayKeys(const ScratchDir& dir, const std::string& notes) {
  {
    std::ofstream in(dir.Path("notes.txt"));
    in << notes;
  }
  return RunMsdsynth(dir, "play keys --audio-api none --midi-in none --seconds 1 < '" +
                              dir.Path("notes.txt") + "'");
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(AudioRate, PlayWarnsOnceForNotesAboveThePlayableRange) {
  ScratchDir dir;
  const Result r = PlayKeys(dir, "note 120 100\nnote 121 100\nnote 60 100\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Count(r.err, "polyphony: note 120 is above the playable range: clamped to note 91"), 1u)
      << r.err;
  EXPECT_EQ(Count(r.err, "above the playable range"), 1u) << r.err;
  const Result in = PlayKeys(dir, "note 60 100\nnote 91 100\n");
  EXPECT_EQ(in.status, 0) << in.err;
  EXPECT_EQ(Count(in.err, "above the playable range"), 0u) << in.err;
}

// An audio-rate model ticks every sample, so `--tick external` (a tick per bang) cannot apply to
// it: one line and exit 1 (issue 25's Clock). Before, the flag was taken and ignored: the model
// still ticked every sample, and a bang did nothing. A control-rate scene still takes it.
TEST(AudioRate, PlayRefusesTickExternalOnAnAudioRateScene) {
  ScratchDir dir;
  const Result r = RunMsdsynth(dir,
                               "play bell --audio-api none --midi-in none --tick external "
                               "--seconds 0.2 < /dev/null");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("--tick external: bell ticks at the audio rate"), std::string::npos)
      << r.err;
  EXPECT_EQ(Count(r.err, "\n"), 1u) << r.err;
  const Result control = RunMsdsynth(dir,
                                     "play sine --audio-api none --midi-in none "
                                     "--tick external --seconds 0.2 < /dev/null");
  EXPECT_EQ(control.status, 0) << control.err;
}

}  // namespace
}  // namespace msd::cli::test
