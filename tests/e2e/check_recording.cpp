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
//       from T0 to T1 seconds after the first onset, the power spectrum averaged over the
//       frames has its loudest peak between HZ/1.25 and 1.25 HZ within 1 % of HZ, and no more
//       than 40 dB below the loudest peak of the whole 50-5000 Hz band (a ringing sound whose
//       fundamental is HZ; no decay asked, and any partial may dominate)
//   check_recording channels FILE.wav "HZ1,HZ2,..."
//       the file has one channel per HZ, and channel k's loudest peak (its frames' power
//       averaged, 50-5000 Hz) is within 1 % of HZk: each port recorded carries its own signal
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fileformats/sound_compare.h"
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

// The loudest peak of a sound's power spectrum averaged over all its frames, between lo and
// hi Hz, refined by a parabola through the dB values of its bin and their neighbours.
double LoudestPeakHz(const std::vector<float>& x, int rate, double lo, double hi) {
  msd::render::SpectrogramOptions fine;
  fine.fftSize = 16384;
  fine.hop = 2048;
  const auto fs = msd::render::ComputeSpectrogram(x, rate, fine);
  std::vector<double> power(fs.bins(), 0.0);
  for (int f = 0; f < fs.frames(); ++f)
    for (int k = 0; k < fs.bins(); ++k) power[k] += std::pow(10.0, fs.db(f, k) / 10.0);
  int best = -1;
  for (int k = 1; k + 1 < fs.bins(); ++k)
    if (fs.BinFrequency(k) >= lo && fs.BinFrequency(k) <= hi &&
        (best < 0 || power[k] > power[best]))
      best = k;
  if (best < 0) return 0;
  auto db = [&](int k) { return 10.0 * std::log10(power[k] + 1e-30); };
  const double l = db(best - 1), c = db(best), r = db(best + 1);
  const double den = l - 2 * c + r;
  return (best + (den != 0 ? 0.5 * (l - r) / den : 0.0)) * fs.binHz();
}

int CheckChannels(const msd::render::WavData& wav, const std::string& list) {
  std::vector<double> want;
  for (std::size_t pos = 0; pos < list.size();) {
    const std::size_t end = std::min(list.find(',', pos), list.size());
    want.push_back(std::atof(list.substr(pos, end - pos).c_str()));
    pos = end + 1;
  }
  Check(wav.channels == static_cast<int>(want.size()),
        std::to_string(wav.channels) + " channels, expected " + std::to_string(want.size()));
  for (int c = 0; c < std::min<int>(wav.channels, static_cast<int>(want.size())); ++c) {
    const double got = LoudestPeakHz(msd::render::Channel(wav, c), wav.sampleRate, 50, 5000);
    char buf[160];
    std::snprintf(buf, sizeof buf, "channel %d: loudest peak %.1f Hz, expected %.1f Hz", c + 1, got,
                  want[c]);
    Check(std::fabs(got - want[c]) < 0.01 * want[c], buf);
  }
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: check_recording frames|notes|peak|channels FILE.wav ARG\n");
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
  if (mode == "channels") return CheckChannels(wav, argv[3]);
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
    // One spectrum for the whole stretch: the frames' powers averaged, in bins of 2.7 Hz at
    // 44.1 kHz. A peak picked frame by frame is not robust here: a second pluck (the scene's
    // own gesture and the client's note land a few hundred ms apart, as the machine's load
    // decides) makes the partials beat, and which of them dominates a frame changes.
    msd::render::SpectrogramOptions fine;
    fine.fftSize = 16384;
    fine.hop = 2048;
    const auto fs = msd::render::ComputeSpectrogram(mono, wav.sampleRate, fine);
    auto at = [&](double t) {
      return std::clamp(static_cast<int>(std::lround(t * wav.sampleRate / fine.hop)), 0,
                        fs.frames() - 1);
    };
    std::vector<double> power(fs.bins(), 0.0);
    for (int f = at(t0 + a); f <= at(t0 + b); ++f)
      for (int k = 0; k < fs.bins(); ++k) power[k] += std::pow(10.0, fs.db(f, k) / 10.0);
    auto db = [&](int k) { return 10.0 * std::log10(power[k] + 1e-30); };
    auto loudest = [&](double lo, double hi) {
      int best = -1;
      for (int k = 1; k + 1 < fs.bins(); ++k)
        if (fs.BinFrequency(k) >= lo && fs.BinFrequency(k) <= hi &&
            (best < 0 || power[k] > power[best]))
          best = k;
      return best;
    };
    const int all = loudest(50, 5000);
    const int near = loudest(hz / 1.25, hz * 1.25);
    if (all < 0 || near < 0) {
      Check(false, "no bins in the bands asked");
      return 1;
    }
    // A parabola through the dB values of the bin and its neighbours.
    const double l = db(near - 1), c = db(near), r = db(near + 1);
    const double den = l - 2 * c + r;
    const double got = (near + (den != 0 ? 0.5 * (l - r) / den : 0.0)) * fs.binHz();
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "%.2f-%.2f s after the onset: the peak near %.1f Hz is at %.1f Hz (within 1 %% "
                  "asked)",
                  a, b, hz, got);
    Check(std::fabs(got - hz) < 0.01 * hz, buf);
    std::snprintf(buf, sizeof buf,
                  "it is %.1f dB below the loudest peak, at %.1f Hz (40 dB at most asked)",
                  db(all) - c, fs.BinFrequency(all));
    Check(db(all) - c <= 40.0, buf);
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
