// `msdsynth compare REFERENCE CANDIDATE [--tolerance-db D] [--frame-tolerance-db F] [--fft N]
// [--hop H] [--max-hz HZ] [--png DIFF.png] [--json OUT.json]`: two sound files compared channel
// by channel through the STFT and the regression metric (docs/regression.md).
// Exit 0: same; 1: differs (or the lengths differ); 2: an error.
#include <cstdio>
#include <exception>
#include <memory>

#include "app/commands.h"
#include "app/comparison_json.h"
#include "app/output_file.h"
#include "fileformats/compare_png.h"
#include "fileformats/sound_compare.h"
#include "fileformats/wav_reader.h"

namespace msd::app {

namespace {

struct CompareCommandOptions {
  std::string reference, candidate, png, json;
  render::SoundCompareOptions compare;
};

int Compare(const CompareCommandOptions& o) {
  render::RegisterInput(o.reference);
  render::RegisterInput(o.candidate);
  CheckOutputs({o.json, o.png});
  const render::WavData ref = render::ReadWav(o.reference);
  const render::WavData cand = render::ReadWav(o.candidate);
  render::SoundComparison c;
  try {
    c = render::CompareSounds(ref, cand, o.compare);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(o.candidate + ": cannot compare with " + o.reference + ": " +
                             e.what());
  }
  // Write both or neither: the JSON first, then the picture; a failure removes what was made.
  if (!o.json.empty()) WriteComparisonJson(o.json, c, o.compare);
  try {
    if (!o.png.empty()) render::WriteComparisonPng(o.png, c);
  } catch (...) {
    if (!o.json.empty()) std::remove(o.json.c_str());
    throw;
  }
  std::printf("%s\n", c.Line().c_str());
  if (c.lengthsDiffer)
    std::printf("lengths differ: %zu frames in %s, %zu in %s (compared over the shorter)\n",
                c.referenceFrames, o.reference.c_str(), c.candidateFrames, o.candidate.c_str());
  // Every command that writes a file says so in one line (issue 30, item 4).
  for (const std::string* f : {&o.json, &o.png})
    if (!f->empty())
      std::fprintf(stderr, "msdsynth: compare: wrote %s: %d channels compared\n", f->c_str(),
                   c.channels);
  return c.same ? 0 : 1;
}

void AddCompareOptions(CLI::App& sub, render::SoundCompareOptions& o) {
  sub.add_option("--tolerance-db", o.tolerance.meanAbsDb,
                 "Tolerance of the mean |dB difference| over the active cells")
      ->transform(Finite(0, 1e6))
      ->capture_default_str();
  sub.add_option("--frame-tolerance-db", o.tolerance.worstFrameLsd,
                 "Tolerance of the worst frame's log-spectral distance (dB)")
      ->transform(Finite(0, 1e6))
      ->capture_default_str();
  sub.add_option("--fft", o.fftSize, "STFT window length N (samples, even)")
      ->transform(Finite(64, 65536))
      ->capture_default_str();
  sub.add_option("--hop", o.hop, "STFT hop (samples, even)")
      ->transform(Finite(2, 65536))
      ->capture_default_str();
  sub.add_option("--max-hz", o.maxHz, "Compare the bins up to here (default: Nyquist)")
      ->transform(Finite(0, 1e7));
}

}  // namespace

Runner AddCompareCommand(CLI::App& app) {
  auto o = std::make_shared<CompareCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Compare two sound files' spectrograms (exit 0 same, 1 differs, 2 error)");
  sub->add_option("reference", o->reference, "The reference sound file (e.g. a golden)")
      ->required();
  sub->add_option("candidate", o->candidate, "The sound file to judge")->required();
  AddCompareOptions(*sub, o->compare);
  sub->add_option("--png", o->png, "Draw reference, candidate and their difference here");
  sub->add_option("--json", o->json, "Write every figure here as JSON");
  return [o] {
    try {
      if (o->compare.fftSize % 2 != 0 || o->compare.hop % 2 != 0)
        throw std::runtime_error("compare: --fft and --hop must be even");
      return Compare(*o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  };
}

}  // namespace msd::app
