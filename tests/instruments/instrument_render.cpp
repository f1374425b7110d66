#include "tests/instruments/instrument_render.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "fileformats/midi_file.h"
#include "render/offline_render.h"

namespace msd::test {

std::string SourcePath(const std::string& relative) {
  return std::string(MSD_SOURCE_DIR) + "/" + relative;
}

SceneDef LoadPresetDef(const std::string& name) {
  return LoadSceneFile(SourcePath("presets/" + name + "/" + name + ".toml"));
}

std::vector<render::TimedMidiEvent> DemoMidi(const SceneDef& def) {
  if (def.demoMidi.empty()) return {};
  return render::ReadMidiFile(def.demoMidi);
}

std::vector<float> RenderMono(const SceneDef& def, const RenderSpec& spec) {
  render::OfflineRenderOptions o;
  o.seconds = spec.seconds;
  o.sampleRate = kRate;
  o.blockFrames = spec.blockFrames;
  o.midi = spec.midi;
  o.tickObserver = spec.tickObserver;
  const render::OfflineRenderResult r = render::RenderOffline(std::make_shared<Scene>(def), o);
  if (r.channels == 1) return r.interleaved;
  std::vector<float> mono(r.interleaved.size() / r.channels, 0.0f);
  for (std::size_t i = 0; i < mono.size(); ++i) {
    float sum = 0.0f;
    for (int c = 0; c < r.channels; ++c) sum += r.interleaved[i * r.channels + c];
    mono[i] = sum / static_cast<float>(r.channels);
  }
  return mono;
}

render::Spectrogram Analyse(const std::vector<float>& mono, int fftSize, int hop) {
  render::SpectrogramOptions o;
  o.fftSize = fftSize;
  o.hop = hop;
  return render::ComputeSpectrogram(mono, kRate, o);
}

int FrameAt(const render::Spectrogram& s, double seconds) {
  const int f = static_cast<int>(std::lround(seconds * s.sampleRate / s.hop));
  return std::clamp(f, 0, s.frames() - 1);
}

double MeanOver(const render::Spectrogram& s, const std::vector<double>& perFrame, double t0,
                double t1) {
  double sum = 0.0;
  int n = 0;
  for (int f = FrameAt(s, t0); f <= FrameAt(s, t1); ++f, ++n) sum += perFrame[f];
  return n > 0 ? sum / n : 0.0;
}

double MaxOver(const render::Spectrogram& s, const std::vector<double>& perFrame, double t0,
               double t1) {
  double best = -1e300;
  for (int f = FrameAt(s, t0); f <= FrameAt(s, t1); ++f) best = std::max(best, perFrame[f]);
  return best;
}

int FirstFrameAbove(const render::Spectrogram& s, const std::vector<double>& perFrame, double t0,
                    double threshold) {
  for (int f = FrameAt(s, t0); f < s.frames(); ++f)
    if (perFrame[f] >= threshold) return f;
  return -1;
}

// The largest sample-to-sample change of x over [from, to): a click or a step.
double LargestStep(const std::vector<double>& x, std::size_t from, std::size_t to) {
  double m = 0;
  for (std::size_t i = std::max<std::size_t>(from, 1); i < to && i < x.size(); ++i)
    m = std::max(m, std::abs(x[i] - x[i - 1]));
  return m;
}

}  // namespace msd::test
