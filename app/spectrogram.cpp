// `msdsynth spectrogram IN.wav -o OUT.png [--csv OUT.csv]`: an STFT with a periodic Hann
// window (default N = 2048, hop 512), in dB, drawn with labelled axes.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/commands.h"
#include "app/progress.h"
#include "fileformats/atomic_file.h"
#include "fileformats/spectrogram.h"
#include "fileformats/spectrogram_csv.h"
#include "fileformats/spectrogram_png.h"
#include "fileformats/wav_reader.h"

namespace msd::app {

namespace {
struct SpectrogramCommandOptions {
  std::string in, png, csv;
  int fft = 2048, hop = 512;
  bool logFreq = false;
  double rangeDb = 90, maxHz = 0, minHz = 20;
  bool quiet = false;
};
}  // namespace

Runner AddSpectrogramCommand(CLI::App& app) {
  auto o = std::make_shared<SpectrogramCommandOptions>();
  CLI::App* sub = app.add_subcommand("spectrogram", "Draw the spectrogram of a WAV file");
  sub->add_option("input", o->in, "Input sound file")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", o->png, "Output PNG")->required();
  sub->add_option("--csv", o->csv, "Also write the spectrogram as CSV (time_s,freq_hz,db)");
  sub->add_option("--fft", o->fft, "Window length N (samples)")->transform(Finite(64, 65536));
  sub->add_option("--hop", o->hop, "Hop (samples)")->transform(Finite(1, 65536));
  sub->add_flag("--log-freq", o->logFreq, "Logarithmic frequency axis");
  sub->add_option("--range-db", o->rangeDb, "Colour range below the peak (dB)")
      ->transform(Finite(10.0, 200.0));
  sub->add_option("--max-hz", o->maxHz, "Top of the frequency axis (default Nyquist)")
      ->transform(Finite(0, 1e7));
  sub->add_option("--min-hz", o->minHz, "Bottom of a log axis")->transform(Finite(1e-3, 1e7));
  sub->add_flag("--quiet", o->quiet, "No summary line");
  return [o] {
    if (o->hop < o->fft / 64)
      throw std::runtime_error("--hop: " + std::to_string(o->hop) +
                               " is below N/64 = " + std::to_string(o->fft / 64) + " for --fft " +
                               std::to_string(o->fft));
    const Progress progress("spectrogram", o->quiet);  // one STFT call: its clock, no line
    render::RegisterInput(o->in);
    const render::WavData wav = render::ReadWav(o->in);
    render::SpectrogramOptions so;
    so.fftSize = o->fft;
    so.hop = o->hop;
    const auto mono = render::MixToMono(wav);
    const render::Spectrogram s = render::ComputeSpectrogram(mono, wav.sampleRate, so);
    render::SpectrogramPngOptions po;
    po.axis = o->logFreq ? render::FrequencyAxis::kLog : render::FrequencyAxis::kLinear;
    po.rangeDb = static_cast<float>(o->rangeDb);
    po.maxHz = o->maxHz;
    po.minHz = o->minHz;
    // Write both or neither: the CSV first, then the PNG; a failure removes what was made.
    if (!o->csv.empty()) render::WriteSpectrogramCsv(o->csv, s);
    try {
      render::WriteSpectrogramPng(o->png, s, po);
    } catch (...) {
      // Only a file this command made: never a device such as /dev/null.
      if (!o->csv.empty() && std::filesystem::is_regular_file(o->csv)) std::remove(o->csv.c_str());
      throw;
    }
    if (!o->quiet) {
      const SoundLevel level = MeasureLevel(wav.interleaved);
      std::fprintf(stderr,
                   "msdsynth: spectrogram: wrote %s%s%s: %.3f s of %s, peak %s, %zu samples "
                   "beyond full scale; %.2f s\n",
                   o->png.c_str(), o->csv.empty() ? "" : " and ", o->csv.c_str(),
                   static_cast<double>(wav.frames()) / wav.sampleRate, o->in.c_str(),
                   Dbfs(level.peak).c_str(), level.beyondFullScale, progress.Seconds());
    }
    return 0;
  };
}

}  // namespace msd::app
