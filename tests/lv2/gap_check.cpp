// Checks the jalv end-to-end recording (run_jalv.sh): usage
//   lv2_gap_check FILE.wav SILENT_SECONDS BLOCK
// The first SILENT_SECONDS are silent (no sample above 1e-6); afterwards the plugin sounds
// (peak above 0.01), and from its first sound to the end no run of silent frames (every
// channel below 1e-6) is longer than BLOCK frames. One line per check; exit 1 on failure.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fileformats/wav_reader.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: lv2_gap_check FILE.wav SILENT_SECONDS BLOCK\n");
    return 2;
  }
  const msd::render::WavData wav = msd::render::ReadWav(argv[1]);
  const double silentSeconds = std::atof(argv[2]);
  const long block = std::atol(argv[3]);
  constexpr float kSilent = 1e-6f;
  const std::size_t frames = wav.frames();
  auto loud = [&](std::size_t f) {
    for (int c = 0; c < wav.channels; ++c)
      if (std::fabs(wav.interleaved[f * wav.channels + c]) > kSilent) return true;
    return false;
  };
  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
    failures += ok ? 0 : 1;
  };
  const auto silentFrames = static_cast<std::size_t>(silentSeconds * wav.sampleRate);
  std::size_t onset = frames;
  for (std::size_t f = 0; f < frames; ++f)
    if (loud(f)) {
      onset = f;
      break;
    }
  check(frames > silentFrames && onset >= silentFrames,
        "silence before the notes: first sound at " +
            std::to_string(double(onset) / wav.sampleRate) + " s of " +
            std::to_string(double(frames) / wav.sampleRate) + " s");
  float peak = 0;
  for (float s : wav.interleaved) peak = std::max(peak, std::fabs(s));
  check(onset < frames && peak > 0.01f, "sound after the notes: peak " + std::to_string(peak));
  std::size_t longest = 0, run = 0, at = 0;
  for (std::size_t f = onset; f < frames; ++f) {
    run = loud(f) ? 0 : run + 1;
    if (run > longest) {
      longest = run;
      at = f + 1 - run;
    }
  }
  check(longest <= static_cast<std::size_t>(block),
        "longest silent run after the first sound: " + std::to_string(longest) + " frames at " +
            std::to_string(double(at) / wav.sampleRate) +
            " s (one block: " + std::to_string(block) + ")");
  return failures == 0 ? 0 : 1;
}
