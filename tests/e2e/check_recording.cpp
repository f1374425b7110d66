// Checks a recording of `msdsynth play` for the end-to-end tests, with render's WAV reader
// and spectrogram helpers. Prints one line per check and exits non-zero on any failure.
//
//   check_recording frames FILE.wav N
//       the file has exactly N frames
//   check_recording notes FILE.wav "T:HZ:DUR,..."
//       T seconds after the first onset (the first sample above -60 dBFS), the dominant peak
//       is within 2 % of HZ for the middle of DUR seconds, and the band around HZ is at
//       least 30 dB louder there than 0.6 s after the note's end
//   check_recording peak FILE.wav "T0:T1:HZ"
//       from T0 to T1 seconds after the first onset, the median dominant peak is within 1 %
//       of HZ or of its 2nd, 3rd or 4th harmonic (a ringing sound: no decay asked)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fileformats/spectral_features.h"
#include "fileformats/spectrogram.h"
#include "fileformats/wav_reader.h"

namespace {

int failures = 0;

void Check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: check_recording frames|notes|peak FILE.wav ARG\n");
    return 2;
  }
  const std::string mode = argv[1];
  const msd::render::WavData wav = msd::render::ReadWav(argv[2]);
  if (mode == "frames") {
    const long want = std::atol(argv[3]);
    Check(static_cast<long>(wav.frames()) == want,
          "length " + std::to_string(wav.frames()) + " frames, expected " + std::to_string(want));
    return failures ? 1 : 0;
  }
  const std::vector<float> mono = msd::render::MixToMono(wav);
  std::size_t onset = 0;
  while (onset < mono.size() && std::fabs(mono[onset]) < 1e-3f) ++onset;
  Check(onset < mono.size(), "the recording has sound (first onset at " +
                                 std::to_string(onset / double(wav.sampleRate)) + " s)");
  if (onset == mono.size()) return 1;
  msd::render::SpectrogramOptions opt;
  opt.fftSize = 4096;
  opt.hop = 480;  // 10 ms
  const auto spec = msd::render::ComputeSpectrogram(mono, wav.sampleRate, opt);
  const auto peak = msd::render::DominantPeakHz(spec, 50, 5000);
  const double t0 = onset / double(wav.sampleRate);
  auto frameAt = [&](double t) {
    return std::clamp(static_cast<int>(std::lround(t / (opt.hop / double(wav.sampleRate)))), 0,
                      spec.frames() - 1);
  };
  if (mode == "peak") {
    double a = 0, b = 0, hz = 0;
    std::sscanf(argv[3], "%lf:%lf:%lf", &a, &b, &hz);
    std::vector<double> peaks;
    for (int f = frameAt(t0 + a); f <= frameAt(t0 + b); ++f) peaks.push_back(peak[f]);
    const double got = Median(peaks);
    // The dominant peak may be a low harmonic of the fundamental (which of them dominates
    // depends on where the string is plucked and heard, and on the window's frames): accept
    // the k-th harmonic of HZ for k = 1..4, each within 1 %. A wrong fundamental does not
    // pass (219.3 Hz expected against 201.6 Hz: no k <= 4 brings one series within 1 % of
    // the other).
    const int k = std::clamp(static_cast<int>(std::lround(got / hz)), 1, 4);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%.2f-%.2f s after the onset: peak %.1f Hz, expected %.1f Hz or a harmonic "
                  "(k = %d)",
                  a, b, got, hz, k);
    Check(std::fabs(got - k * hz) < 0.01 * k * hz, buf);
    return failures ? 1 : 0;
  }
  const std::string list = argv[3];
  std::size_t pos = 0;
  while (pos < list.size()) {
    const std::size_t end = std::min(list.find(',', pos), list.size());
    double t = 0, hz = 0, dur = 0;
    std::sscanf(list.substr(pos, end - pos).c_str(), "%lf:%lf:%lf", &t, &hz, &dur);
    pos = end + 1;
    // The middle half of the note, past the window's reach into its edges.
    std::vector<double> peaks;
    for (int f = frameAt(t0 + t + dur * 0.25); f <= frameAt(t0 + t + dur * 0.75); ++f)
      peaks.push_back(peak[f]);
    const double got = Median(peaks);
    char buf[200];
    std::snprintf(buf, sizeof buf, "at %.2f s after the onset: peak %.1f Hz, expected %.1f Hz", t,
                  got, hz);
    Check(std::fabs(got - hz) < 0.02 * hz, buf);
    const auto band = msd::render::BandEnergyDb(spec, hz * 0.97, hz * 1.03);
    const double during = band[frameAt(t0 + t + dur * 0.5)];
    const double after = band[frameAt(t0 + t + dur + 0.6)];
    std::snprintf(buf, sizeof buf, "%.1f Hz band %.1f dB during the note, %.1f dB 0.6 s after it",
                  hz, during, after);
    Check(during - after > 30, buf);
  }
  return failures ? 1 : 0;
}
